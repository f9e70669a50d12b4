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

\*---------------------------------------------------------------------------*/

#include "wallLaw.H"
#include "error.H"

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

constexpr Foam::scalar Foam::wallLaw::kappaDefault;
constexpr Foam::scalar Foam::wallLaw::EDefault;
constexpr Foam::scalar Foam::wallLaw::roughConstant;


// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

Foam::scalar Foam::wallLaw::yPlusLam(const scalar kappa, const scalar E)
{
    if (kappa <= 0 || E <= 1)
    {
        FatalErrorInFunction
            << "needs kappa > 0 and E > 1, not kappa = " << kappa
            << ", E = " << E << exit(FatalError);
    }

    // Fixed point of y+ = ln(E y+)/kappa from 11, as OpenFOAM's
    // nutWallFunction::yPlusLam; iterated to round-off here
    scalar ypl = 11.0;
    for (int i = 0; i < 200; ++i)
    {
        const scalar next = std::log(max(E*ypl, 1.0))/kappa;
        if (mag(next - ypl) < 1e-15*ypl)
        {
            return next;
        }
        ypl = next;
    }
    return ypl;
}


Foam::scalar Foam::wallLaw::smoothFrictionVelocity
(
    const scalar Up,
    const scalar y,
    const scalar nu,
    const scalar kappa,
    const scalar E
)
{
    if (y <= 0 || nu <= 0)
    {
        FatalErrorInFunction
            << "needs a positive wall distance and viscosity, not y = " << y
            << ", nu = " << nu << exit(FatalError);
    }

    const scalar U = mag(Up);
    if (U == 0)
    {
        return 0;
    }

    // Viscous sublayer: u* = sqrt(nu U/y)
    const scalar uTauLam = std::sqrt(nu*U/y);
    if (y*uTauLam/nu <= yPlusLam(kappa, E))
    {
        return uTauLam;
    }

    // Log law: g(u) = (u/kappa) ln(E y u/nu) - U = 0. g is increasing and
    // convex where E y u/nu > 1/e; the sublayer estimate lies left of the
    // root, the first Newton step lands right of it and the iteration then
    // decreases monotonically to the root.
    const scalar c = E*y/nu;
    scalar u = uTauLam;
    for (int iter = 0; iter < 100; ++iter)
    {
        const scalar lnArg = std::log(c*u);
        const scalar g = u*lnArg/kappa - U;
        const scalar dg = (lnArg + 1.0)/kappa;
        const scalar du = g/dg;
        u -= du;
        if (u <= 0)
        {
            break;
        }
        if (mag(du) < 1e-14*u)
        {
            return u;
        }
    }

    FatalErrorInFunction
        << "log law did not converge for U = " << U << ", y = " << y
        << ", nu = " << nu << exit(FatalError);
    return 0;
}


Foam::scalar Foam::wallLaw::roughFrictionVelocity
(
    const scalar Up,
    const scalar y,
    const scalar roughness,
    const scalar kappa
)
{
    if (y <= 0 || roughness <= 0 || kappa <= 0)
    {
        FatalErrorInFunction
            << "needs y, roughness and kappa positive, not y = " << y
            << ", roughness = " << roughness << ", kappa = " << kappa
            << exit(FatalError);
    }

    const scalar uPlus = std::log(y/roughness)/kappa + roughConstant;
    if (uPlus <= 0)
    {
        FatalErrorInFunction
            << "the fully rough log law does not apply at y = " << y
            << " m for roughness " << roughness << " m (y/k_s = "
            << y/roughness << " gives u+ = " << uPlus << " <= 0): the"
            << " near-wall cells are far finer than the roughness"
            << exit(FatalError);
    }

    return mag(Up)/uPlus;
}


Foam::scalar Foam::wallLaw::frictionVelocity
(
    const scalar Up,
    const scalar y,
    const scalar nu,
    const scalar roughness,
    const scalar kappa,
    const scalar E
)
{
    if (roughness < 0)
    {
        FatalErrorInFunction
            << "roughness must be >= 0, not " << roughness
            << exit(FatalError);
    }

    if (roughness == 0)
    {
        return smoothFrictionVelocity(Up, y, nu, kappa, E);
    }

    // The two log laws meet at k_s+ = exp(kappa 8.5 - ln E) (3.33 for
    // kappa 0.41, E 9.8): the wall is rough above, smooth below
    const scalar uRough = roughFrictionVelocity(Up, y, roughness, kappa);
    const scalar ksPlusCross = std::exp(kappa*roughConstant - std::log(E));
    if (roughness*uRough/nu >= ksPlusCross)
    {
        return uRough;
    }
    return smoothFrictionVelocity(Up, y, nu, kappa, E);
}


// ************************************************************************* //
