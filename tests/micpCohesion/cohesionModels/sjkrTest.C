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
    SJKR and SJKR2 cohesion forces for unequal radii and for a wall against
    values computed by hand, and the resting overlap of two cohesive
    spheres integrated to rest against the closed-form force balance.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"
#include "twoParticleContact.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar chi = 1e4;

scalar cohesionForce(const std::string& model, const contactGeometry& g)
{
    const contactLaw law
    (
        makeDict
        (
            lawText
            (
                "contactModel hertzMindlin; cohesionModel " + model + ";",
                1.0, 0.5, 0, chi
            )
        )
    );
    const label j = g.wall ? 1 : 0;
    scalar Fcoh = 0;
    law.visit
    (
        [&](const auto& kernel)
        {
            contactHistory h;
            contactForce f;
            kernel.evaluate(law.pair(0, j), g, 1e-7, h, f);
            Fcoh = f.cohesionForce;
        }
    );
    return Fcoh;
}

//- Expect the cohesion force of model on the contact g to be F [N], within
//  1e-6 relative (the hand values are given to 7 digits)
void expectCohesionForce
(
    const std::string& model,
    const contactGeometry& g,
    const scalar F
)
{
    EXPECT_NEAR(cohesionForce(model, g), F, 1e-6*mag(F)) << model;
}

} // End anonymous namespace


TEST(sjkr, unequalSpheres)
{
    // R_i = 0.5 mm, R_j = 0.3 mm, d_n = 10 um -> r = 0.79 mm.
    // (r - Ri - Rj) = -1.0e-5, (r + Ri - Rj) = 9.9e-4,
    // (r - Ri + Rj) = 5.9e-4,  (r + Ri + Rj) = 1.59e-3 m
    // A = (pi/4) 1e-5 * 9.9e-4 * 5.9e-4 * 1.59e-3 / 0.79e-3^2
    //   = (pi/4) 9.28719e-15/6.241e-7 = (pi/4) 1.488093e-8
    //   = 1.168746e-8 m^2;  F = -chi A = -1.168746e-4 N
    expectCohesionForce
    (
        "sjkr", restingPair(0.5e-3, 0.3e-3, 10e-6), -1.168746e-4
    );
}


TEST(sjkr, wall)
{
    // R = 0.5 mm, d_n = 10 um, r = 0.49 mm:
    // A = pi (0.25e-6 - 0.2401e-6) = pi 9.9e-9 = 3.110177e-8 m^2
    expectCohesionForce("sjkr", restingOnWall(0.5e-3, 10e-6), -3.110177e-4);
}


TEST(sjkr2, unequalSpheres)
{
    // R* = 0.1875 mm: A = 2 pi (2 R*) d_n = 2 pi 3.75e-4 1e-5
    //   = 2.356194e-8 m^2
    expectCohesionForce
    (
        "sjkr2", restingPair(0.5e-3, 0.3e-3, 10e-6), -2.356194e-4
    );
}


TEST(sjkr2, wall)
{
    // A = 2 pi R_i (R_i - r) = 2 pi 0.5e-3 1e-5 = 3.141593e-8 m^2
    expectCohesionForce("sjkr2", restingOnWall(0.5e-3, 10e-6), -3.141593e-4);
}


TEST(sjkr, equilibriumOverlapOfTwoCohesiveSpheres)
{
    // Two equal sand spheres R released with a small overlap, e = 0.5:
    // they settle where the Hertz repulsion balances the SJKR pull
    // (testContactLaws::sjkrEquilibriumOverlap: bisection on the balance)
    const scalar R = 0.385e-3;
    const scalar chiHigh = 2e5;
    const scalar dEq = sjkrEquilibriumOverlap(R, chiHigh);

    const contactLaw law
    (
        makeDict
        (
            lawText
            (
                "contactModel hertzMindlin; cohesionModel sjkr;",
                0.5, 0.5, 0, chiHigh
            )
        )
    );
    const twoParticleContact pair
    (
        law, 0, 0, R, R, sphereMass(R), sphereMass(R)
    );

    // Contact time scale ~ 2.9 (m*^2/(R* E*^2 v))^(1/5): with dt = 1e-8 s
    // the oscillation (period ~ 1e-5 s here) has > 1000 steps; settled to
    // a net force below 1e-9 of the cohesion, the overlap is within
    // ~1e-9 relative of the balance: 1e-6 tolerance.
    const twoParticleContact::restResult res =
        pair.settle(0.1*dEq, 1e-8, 0.1);

    ASSERT_TRUE(res.converged);
    EXPECT_NEAR(res.overlap, dEq, 1e-6*dEq);
}


// ************************************************************************* //
