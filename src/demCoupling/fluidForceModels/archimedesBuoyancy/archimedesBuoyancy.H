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
    No coefficients. The class is made by explicitFluidForce
    (fluidForcePhysics.H).

See also
    Foam::fluidForcePhysics
    Foam::fluidForce

SourceFiles
    (header only; registered by fluidForce/fluidForces.C, generated)

\*---------------------------------------------------------------------------*/

#ifndef archimedesBuoyancy_H
#define archimedesBuoyancy_H

#include "fluidForcePhysics.H"

registerFluidForce(archimedesBuoyancy)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The force -rho_f g V_p [N]
explicitFluidForce(archimedesBuoyancy, -fluid.rho*p.volume()*fluid.g);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
