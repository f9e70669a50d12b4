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
    Foam::pressureGradientForce

Group
    grpDemCoupling

Description
    Pressure-gradient force on a grain (CFDEMcoupling-PUBLIC 3.8.1 gradPForce):
    \f[
        \vec F = -V_p \nabla p
    \f]
    with p in Pa (efaDemFoam's kinematic p times rho). The kinematic p of the
    solver excludes the hydrostatic part, so buoyancy is a separate model
    (archimedesBuoyancy); use one of the two, never the hydrostatic part twice.

Usage
    \verbatim
    forceModels     (... pressureGradient ...);
    \endverbatim
    No coefficients.

SourceFiles
    pressureGradientForce.C

\*---------------------------------------------------------------------------*/

#ifndef pressureGradientForce_H
#define pressureGradientForce_H

#include "fluidForceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class pressureGradientForce Declaration
\*---------------------------------------------------------------------------*/

class pressureGradientForce
:
    public fluidForceModel
{

public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Constructors

        //- Construct from the coupling dictionary and the fluid
        pressureGradientForce(const dictionary& dict, const fluidProperties& fluid);


    //- Destructor
    virtual ~pressureGradientForce() = default;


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
