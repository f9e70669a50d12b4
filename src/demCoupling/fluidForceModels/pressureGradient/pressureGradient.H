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
    Foam::pressureGradient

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
    No coefficients. The class is made by explicitFluidForce
    (fluidForcePhysics.H).

See also
    Foam::fluidForcePhysics
    Foam::fluidForce

SourceFiles
    (header only; registered by fluidForce/fluidForces.C, generated)

\*---------------------------------------------------------------------------*/

#ifndef pressureGradient_H
#define pressureGradient_H

#include "fluidForcePhysics.H"

registerFluidForce(pressureGradient)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The force -V_p grad(p), p in Pa [N]
explicitFluidForce(pressureGradient, -p.volume()*f.gradP);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
