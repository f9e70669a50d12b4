/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Class
    Foam::cohesionModels::noCohesion

Group
    grpMicpCohesion

Description
    No cohesion (LIGGGHTS 'cohesion off'). The kernel returns zero and
    compiles away.

Usage
    \verbatim
    cohesionModel   none;
    \endverbatim

SourceFiles
    (header only; registered by contactLaw/contactLawModels.C, generated)

\*---------------------------------------------------------------------------*/

#ifndef cohesionModels_noCohesion_H
#define cohesionModels_noCohesion_H

#include "cohesionModel.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactPairCoefficients.H"

registerContactLawModel(cohesion, noCohesion)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*                         Class noCohesion Declaration
\*---------------------------------------------------------------------------*/

class noCohesion
:
    public cohesionModel
{
public:

    //- The inline kernel
    struct kernel
    :
        public cohesionModel::kernelBase
    {
        //- Cohesion part of the normal force: none
        inline scalar normalForce
        (
            const contactPairCoefficients&,
            const contactGeometry&,
            contactHistory&
        ) const
        {
            return 0;
        }
    };


    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the contact law dictionary
        explicit noCohesion(const dictionary&)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
