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
    Foam::cohesionModels::sjkr2

Group
    grpMicpCohesion

Description
    Modified simplified JKR cohesion, LIGGGHTS 'cohesion sjkr2'
    (cohesion_model_sjkr2.h):
    \f[
        F_{coh} = -\chi A \quad \text{along } e_n, \text{ while } d_n > 0
    \f]
    \f[
        A = 2\pi (2R^*) d_n \quad \text{(particle-particle)}, \qquad
        A = 2\pi R_i (R_i - r) \quad \text{(wall)}
    \f]
    i.e. twice the small-overlap SJKR area between particles.

Usage
    \verbatim
    cohesionModel   sjkr2;
    \endverbatim

SourceFiles
    (header only; registered by contactLaw/contactLawModels.C, generated)

\*---------------------------------------------------------------------------*/

#ifndef cohesionModels_sjkr2_H
#define cohesionModels_sjkr2_H

#include "sjkr.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactPairCoefficients.H"
#include "mathematicalConstants.H"

registerContactLawModel(cohesion, sjkr2)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*                           Class sjkr2 Declaration
\*---------------------------------------------------------------------------*/

class sjkr2
:
    public cohesionModel
{
public:

    // Static Member Functions

        //- The SJKR2 area of a contact
        inline static scalar contactArea(const contactGeometry& g)
        {
            constexpr scalar twoPi = constant::mathematical::twoPi;
            return
                g.wall
              ? twoPi*g.radiusI*(g.radiusI - g.distance)
              : twoPi*2*g.effectiveRadius*g.overlap;
        }


    //- The inline kernel: -chi A, A the SJKR2 area (sjkr.H)
    typedef sjkrKernel<sjkr2> kernel;


    //- Runtime type information
    TypeName("sjkr2");


    // Constructors

        //- Construct from the contact law dictionary
        explicit sjkr2(const dictionary&)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
