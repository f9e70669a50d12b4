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
    Foam::fluidForcePhysics

Group
    grpDemCoupling

Description
    What a fluid force model states, and the defaults of what it need not.
    A model derives from this class and gives:
    - its coefficients, read in its constructor from the dictionary it gets
      (the sub-dictionary <name>Coeffs of 'coupling', or 'coupling' itself
      if there is none); a model with none inherits the constructor;
    - \c exchangedWithFluid, whether the reaction of the force enters the
      fluid's momentum exchange term (model A: drag and lift do);
    - one or both parts of its force on a grain,
      \f[
          \vec F = \vec F_e + K (\vec U_f - \vec v)
      \f]
      force() the explicit part F_e [N], dragCoeff() the drag coefficient
      K [kg/s]; the part it does not give is zero (the defaults below).

    A model is one header (plus a .C if it has code to compile), in its
    folder under fluidForceModels, whose first line after its includes is
    \verbatim
    registerFluidForce(name)
    \endverbatim
    the build (makeFluidForces) then makes it selectable as 'name' in
    forceModels (makeFluidForce, fluidForce.H, in the generated
    fluidForce/fluidForces.C).

    A model that is only an explicit force with no coefficients, not
    exchanged with the fluid, is one line (explicitFluidForce below):
    \verbatim
    explicitFluidForce(pressureGradient, -p.volume()*f.gradP);
    \endverbatim
    the expression of its force [N] in p (grain), f (fluidAtGrain) and
    fluid (fluidProperties).

Usage
    pressureGradient.H is a model with an explicit force and no
    coefficients (explicitFluidForce), diFeliceDrag.H one with a drag
    coefficient and a coefficient (its Coeffs sub-dictionary).

SourceFiles
    fluidForcePhysics.H

\*---------------------------------------------------------------------------*/

#ifndef fluidForcePhysics_H
#define fluidForcePhysics_H

#include "fluidForceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Registration line of a force header (read by makeFluidForces): a forward
//  declaration of Foam::<Name>
#define registerFluidForce(Name)                                              \
    namespace Foam { class Name; }


namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class fluidForcePhysics Declaration
\*---------------------------------------------------------------------------*/

class fluidForcePhysics
{
public:

    // Public Data Types

        //- The fluid's properties (SI)
        typedef fluidForceModel::fluidProperties fluidProperties;

        //- The grain, as a fluid force needs it
        typedef fluidForceModel::grain grain;

        //- The fluid at the grain's position
        typedef fluidForceModel::fluidAtGrain fluidAtGrain;


    // Constructors

        //- Construct with no coefficients
        fluidForcePhysics() = default;

        //- Construct from the coefficients of a model that has none
        //  (inherited: using fluidForcePhysics::fluidForcePhysics)
        explicit fluidForcePhysics(const dictionary&)
        {}


    // Member Functions

        //- The explicit force [N]: none unless the model gives one
        vector force
        (
            const grain&,
            const fluidAtGrain&,
            const fluidProperties&
        ) const
        {
            return Zero;
        }

        //- The drag coefficient K [kg/s]: none unless the model gives one
        scalar dragCoeff
        (
            const grain&,
            const fluidAtGrain&,
            const fluidProperties&
        ) const
        {
            return 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The class Foam::<Name> of a force that is only an explicit part, given by
//  Expression in p (grain), f (fluidAtGrain) and fluid (fluidProperties),
//  with no coefficients and not exchanged with the fluid (balanced inside
//  the fluid equations, model A). Use inside namespace Foam.
#define explicitFluidForce(Name, Expression)                                  \
                                                                              \
    class Name                                                                \
    :                                                                         \
        public fluidForcePhysics                                              \
    {                                                                         \
    public:                                                                   \
                                                                              \
        static constexpr bool exchangedWithFluid = false;                     \
                                                                              \
        using fluidForcePhysics::fluidForcePhysics;                           \
                                                                              \
        vector force                                                          \
        (                                                                     \
            const grain& p,                                                   \
            const fluidAtGrain& f,                                            \
            const fluidProperties& fluid                                      \
        ) const                                                               \
        {                                                                     \
            return Expression;                                                \
        }                                                                     \
    }


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
