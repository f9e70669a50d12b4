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
    Foam::viscousForce

Group
    grpDemCoupling

Description
    Viscous (stress-divergence) force on a grain (CFDEMcoupling-PUBLIC
    3.8.1 viscForce):
    \f[
        \vec F = V_p \nabla\cdot\tau, \quad
        \nabla\cdot\tau = \nabla\cdot\left(\rho\nu_{eff}
            (\nabla U + \nabla U^T - \tfrac{2}{3}\nabla\cdot U\, I)\right)
    \f]

Usage
    \verbatim
    forceModels     (... viscousForce ...);
    \endverbatim
    No coefficients.

SourceFiles
    viscousForce.C

\*---------------------------------------------------------------------------*/

#ifndef viscousForce_H
#define viscousForce_H

#include "fluidForceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class viscousForce Declaration
\*---------------------------------------------------------------------------*/

class viscousForce
:
    public fluidForceModel
{

public:

    //- Runtime type information
    TypeName("viscousForce");


    // Constructors

        //- Construct from the coupling dictionary and the fluid
        viscousForce(const dictionary& dict, const fluidProperties& fluid);


    //- Destructor
    virtual ~viscousForce() = default;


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
