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
    Foam::nearBedForcingModel

Group
    grpDemCoupling

Description
    Base class of the near-bed stochastic forcing (run-time selectable, the
    entry 'nearBedForcing' of the 'coupling' dictionary of
    constant/demCloudProperties, default none): a factor f(t) >= 0 by which
    demFluidCoupling multiplies the drag coefficient K of the exposed grains
    (those whose centre is in the model's near-bed region), so that their
    drag K (U_f - v), and its reaction on the fluid, fluctuate as the wall
    shear stress of the turbulent channel does, beyond what the RANS flow
    and the Gosman-Ioannides eddies give.

    The factor is a function of the CFD time index (one value per CFD step,
    the same for every grain in the region). A model with a state (e.g. a
    random sequence) attached to the Time (New with the registry, as
    demFluidCoupling selects it) writes that state with the fields at every
    write time and reads it back at a restart (uniformState), so
    that a restarted run continues where the run was written.

SourceFiles
    nearBedForcingModel.C
    nearBedForcingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef nearBedForcingModel_H
#define nearBedForcingModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class objectRegistry;

/*---------------------------------------------------------------------------*\
                    Class nearBedForcingModel Declaration
\*---------------------------------------------------------------------------*/

class nearBedForcingModel
{
public:

    //- Runtime type information
    TypeName("nearBedForcingModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            nearBedForcingModel,
            dictionary,
            (const dictionary& dict, const scalar nu),
            (dict, nu)
        );


    // Constructors

        //- Construct from the coupling dictionary and the fluid's kinematic
        //  viscosity [m2/s]
        nearBedForcingModel(const dictionary& dict, const scalar nu);

        //- No copy construct
        nearBedForcingModel(const nearBedForcingModel&) = delete;

        //- No copy assignment
        void operator=(const nearBedForcingModel&) = delete;


    // Selectors

        //- Select by the entry 'nearBedForcing' of the coupling dictionary
        //  (default none); the model reads <name>Coeffs
        static autoPtr<nearBedForcingModel> New
        (
            const dictionary& couplingDict,
            const scalar nu
        );

        //- Select as above and attach the model to the Time (its restart
        //  state written with the fields, read at a restart)
        static autoPtr<nearBedForcingModel> New
        (
            const dictionary& couplingDict,
            const scalar nu,
            const objectRegistry& runTime
        );


    //- Destructor
    virtual ~nearBedForcingModel() = default;


    // Member Functions

        //- Whether the model changes any force (none: false)
        virtual bool active() const = 0;

        //- Whether a grain centred at x is exposed to the forcing
        virtual bool exposed(const point& x) const = 0;

        //- The drag factor f >= 0 of the CFD step of this time index, for
        //  CFD steps of deltaT [s]
        virtual scalar factor(const label timeIndex, const scalar deltaT) = 0;

        //- Attach to the Time: write the restart state with the fields
        //  (none: nothing to write)
        virtual void attach(const objectRegistry&)
        {}

        //- Called at a restart from a written time (time index > 0)
        virtual void restart(const scalar time, const label timeIndex) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
