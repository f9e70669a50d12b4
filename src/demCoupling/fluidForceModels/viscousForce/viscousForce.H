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
    No coefficients. The class is made by explicitFluidForce
    (fluidForcePhysics.H).

See also
    Foam::fluidForcePhysics
    Foam::fluidForce

SourceFiles
    (header only; registered by fluidForce/fluidForces.C, generated)

\*---------------------------------------------------------------------------*/

#ifndef viscousForce_H
#define viscousForce_H

#include "fluidForcePhysics.H"

registerFluidForce(viscousForce)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The force V_p div(tau) [N]
explicitFluidForce(viscousForce, p.volume()*f.divTau);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
