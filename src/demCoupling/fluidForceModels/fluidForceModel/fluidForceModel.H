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
    Foam::fluidForceModel

Group
    grpDemCoupling

Description
    Base class of the fluid forces on a grain (run-time selectable, a list
    'forceModels' in the 'coupling' dictionary of constant/demCloudProperties).

    Each model adds to the force on one grain in the form
    \f[
        \vec F = \vec F_e + K (\vec U_f - \vec v)
    \f]
    with an explicit part F_e [N] held over the CFD step and a drag
    coefficient K [kg/s] that the DEM applies with the grain's current
    velocity at every sub-step (semi-implicit drag, as CFDEMcoupling and
    DPMFoam treat it).

    In the volume-averaged equations of "model A" (Zhou et al. 2010, J.
    Fluid Mech. 661, 482-510, Table 1) only the drag (and lift) reaction
    enters the fluid's exchange term; the pressure-gradient and viscous
    forces on the grains are balanced by the alpha-weighting of the fluid's
    pressure and stress terms, and buoyancy by the hydrostatic part of the
    pressure, which the kinematic p of efaDemFoam does not contain.
    exchangedWithFluid() says which kind a model is.

    A force model is a small class with its physics and its coefficients
    (see fluidForcePhysics), made selectable by makeFluidForce (fluidForce);
    this base is the interface demFluidCoupling uses.

See also
    Foam::fluidForce
    Foam::fluidForcePhysics

SourceFiles
    fluidForceModel.C
    fluidForceModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef fluidForceModel_H
#define fluidForceModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "vector.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class fluidForceModel Declaration
\*---------------------------------------------------------------------------*/

class fluidForceModel
{
public:

    // Public Data Types

        //- The fluid's properties (SI)
        struct fluidProperties
        {
            //- Density [kg/m3]
            scalar rho;
            //- Kinematic viscosity [m2/s]
            scalar nu;
            //- Gravitational acceleration [m/s2]
            vector g;
        };

        //- The grain, as a fluid force needs it
        struct grain
        {
            //- Diameter [m]
            scalar d;
            //- Velocity [m/s]
            vector v;

            //- Volume of the sphere [m3]
            scalar volume() const
            {
                return constant::mathematical::pi*pow3(d)/6;
            }
        };

        //- The fluid at the grain's position
        struct fluidAtGrain
        {
            //- Interstitial fluid velocity [m/s]
            vector U;
            //- Fluid volume fraction [-]
            scalar alpha;
            //- Pressure gradient [Pa/m]
            vector gradP;
            //- Divergence of the fluid stress, div(tau) [N/m3]
            vector divTau;
        };


protected:

    // Protected Data

        //- The fluid's properties
        const fluidProperties fluid_;


public:

    //- Runtime type information
    TypeName("fluidForceModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            fluidForceModel,
            dictionary,
            (const dictionary& dict, const fluidProperties& fluid),
            (dict, fluid)
        );


    // Constructors

        //- Construct from the coupling dictionary and the fluid
        fluidForceModel(const dictionary& dict, const fluidProperties& fluid);

        //- No copy construct
        fluidForceModel(const fluidForceModel&) = delete;

        //- No copy assignment
        void operator=(const fluidForceModel&) = delete;


    // Selectors

        //- Select by name; the model reads its coefficients from the
        //  sub-dictionary <name>Coeffs of dict, if it has any
        static autoPtr<fluidForceModel> New
        (
            const word& modelName,
            const dictionary& dict,
            const fluidProperties& fluid
        );


    //- Destructor
    virtual ~fluidForceModel() = default;


    // Member Functions

        //- Whether the reaction of this force enters the fluid's momentum
        //  exchange term (model A: drag and lift do)
        virtual bool exchangedWithFluid() const = 0;

        //- Add this force on one grain: to the explicit force [N] and the
        //  drag coefficient K [kg/s]
        virtual void add
        (
            const grain& p,
            const fluidAtGrain& f,
            vector& explicitForce,
            scalar& dragCoeff
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
