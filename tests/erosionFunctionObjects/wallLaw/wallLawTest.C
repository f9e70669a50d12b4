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

Description
    wallLaw: the friction velocity is recovered from velocities built
    forward from a chosen u_tau with the law itself (the inverse problem is
    what the code solves), and yPlusLam against OpenFOAM's published value.

\*---------------------------------------------------------------------------*/

#include "wallLaw.H"
#include "error.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(wallLaw, yPlusLamIsOpenFOAMs)
{
    // OpenFOAM prints yPlusLam = 11.53 for kappa 0.41, E 9.8 (its
    // nutWallFunction header); 4 significant figures.
    EXPECT_NEAR(wallLaw::yPlusLam(0.41, 9.8), 11.53, 0.005);
}


TEST(wallLaw, smoothLogLawRecoversFrictionVelocity)
{
    // Forward: U = (u/kappa) ln(E y+), y+ = y u/nu; for y+ of 15 to 500
    // the code must return u to the Newton tolerance (1e-12 relative).
    const scalar nu = 1e-6, kappa = 0.41, E = 9.8;
    for (const scalar uTau : {0.005, 0.02, 0.05})
    {
        for (const scalar yPlus : {15.0, 30.0, 100.0, 500.0})
        {
            const scalar y = yPlus*nu/uTau;
            const scalar U = uTau/kappa*std::log(E*yPlus);
            EXPECT_NEAR
            (
                wallLaw::smoothFrictionVelocity(U, y, nu),
                uTau,
                1e-12*uTau
            );
        }
    }
}


TEST(wallLaw, viscousSublayerBelowYPlusLam)
{
    // Forward: U = u y+ (u+ = y+) for y+ = 1, 5, 11
    const scalar nu = 1e-6;
    for (const scalar yPlus : {1.0, 5.0, 11.0})
    {
        const scalar uTau = 0.02;
        const scalar y = yPlus*nu/uTau;
        const scalar U = uTau*yPlus;
        EXPECT_NEAR
        (
            wallLaw::smoothFrictionVelocity(U, y, nu), uTau, 1e-12*uTau
        );
    }
    EXPECT_EQ(wallLaw::smoothFrictionVelocity(0, 1e-3, nu), 0);
}


TEST(wallLaw, fullyRoughLaw)
{
    // Forward: U = u (ln(y/k_s)/kappa + 8.5), explicit: exact to round-off
    const scalar uTau = 0.03, ks = 0.385e-3, kappa = 0.41;
    for (const scalar y : {0.2e-3, 1e-3, 5e-3})
    {
        const scalar U = uTau*(std::log(y/ks)/kappa + 8.5);
        EXPECT_NEAR
        (
            wallLaw::roughFrictionVelocity(U, y, ks), uTau, 1e-14
        );
        // k_s+ = 0.385e-3*0.03/1e-6 = 11.6 > 3.33: the rough law governs,
        // even where y+ = 6 would put the smooth wall in its sublayer
        EXPECT_NEAR
        (
            wallLaw::frictionVelocity(U, y, 1e-6, ks), uTau, 1e-14
        );
    }

    // y far below k_s: u+ <= 0, the law does not apply
    EXPECT_THROW(wallLaw::roughFrictionVelocity(1, 1e-6, 1e-3), Foam::error);
}


TEST(wallLaw, hydraulicallySmoothRoughWallUsesSmoothLaw)
{
    // k_s+ = 1e-6*0.02/1e-6 = 0.02 << 3.33: the smooth law governs
    const scalar nu = 1e-6, uTau = 0.02, yPlus = 50, ks = 1e-6;
    const scalar y = yPlus*nu/uTau;
    const scalar U = uTau/0.41*std::log(9.8*yPlus);
    EXPECT_NEAR(wallLaw::frictionVelocity(U, y, nu, ks), uTau, 1e-12*uTau);
    EXPECT_THROW(wallLaw::frictionVelocity(U, y, nu, -1), Foam::error);
}


// ************************************************************************* //
