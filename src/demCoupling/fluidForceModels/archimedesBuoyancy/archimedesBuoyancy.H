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
    Foam::archimedesBuoyancy

Group
    grpDemCoupling

Description
    Buoyancy of a grain, Archimedes (CFDEMcoupling-PUBLIC 3.8.1 Archimedes):
    \f[
        \vec F = -\rho_f \vec g V_p
    \f]
    efaDemFoam's p has no hydrostatic part, so this is the only place
    buoyancy enters; the grain's weight is the DEM cloud's gravity.

Usage
    \verbatim
    forceModels     (... archimedesBuoyancy ...);
    \endverbatim
    No coefficients.

SourceFiles
    archimedesBuoyancy.C

\*---------------------------------------------------------------------------*/

#ifndef archimedesBuoyancy_H
#define archimedesBuoyancy_H

#include "fluidForceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class archimedesBuoyancy Declaration
\*---------------------------------------------------------------------------*/

class archimedesBuoyancy
:
    public fluidForceModel
{

public:

    //- Runtime type information
    TypeName("archimedesBuoyancy");


    // Constructors

        //- Construct from the coupling dictionary and the fluid
        archimedesBuoyancy(const dictionary& dict, const fluidProperties& fluid);


    //- Destructor
    virtual ~archimedesBuoyancy() = default;


    // Member Functions

        //- Balanced inside the fluid equations (model A): not exchanged
        virtual bool exchangedWithFluid() const
        {
            return false;
        }

        //- Add the force on one grain
        virtual void add
        (
            const grain& p,
            const fluidAtGrain& f,
            vector& explicitForce,
            scalar& dragCoeff
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
