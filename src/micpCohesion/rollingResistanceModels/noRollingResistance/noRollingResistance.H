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
    Foam::rollingResistanceModels::noRollingResistance

Group
    grpMicpCohesion

Description
    No rolling resistance (LIGGGHTS 'rolling_friction off').

Usage
    \verbatim
    rollingResistanceModel  none;
    \endverbatim

SourceFiles
    (header only; registered by contactLaw/contactLawModels.C, generated)

\*---------------------------------------------------------------------------*/

#ifndef rollingResistanceModels_noRollingResistance_H
#define rollingResistanceModels_noRollingResistance_H

#include "rollingResistanceModel.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactForce.H"
#include "contactStiffness.H"
#include "contactPairCoefficients.H"

registerContactLawModel(rollingResistance, noRollingResistance)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace rollingResistanceModels
{

/*---------------------------------------------------------------------------*                     Class noRollingResistance Declaration
\*---------------------------------------------------------------------------*/

class noRollingResistance
:
    public rollingResistanceModel
{
public:

    //- The inline kernel
    struct kernel
    {
        //- No rolling torque
        inline void apply(applyKernelParameters) const
        {}
    };


    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the contact law dictionary
        explicit noRollingResistance(const dictionary&)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace rollingResistanceModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
