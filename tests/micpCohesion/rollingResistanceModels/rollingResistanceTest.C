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
    Rolling resistance: the torque of constantDirectionalTorque is
    mu_r R* |F_n| against the rolling direction; the epsd spring grows as
    k_r theta with k_r = 2.25 k_n mu_r^2 R*^2 (Ai et al. 2011) and is
    capped at mu_r R* |F_n|.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// Two equal sand spheres R = 0.385 mm, d_n = 2 um, e = 1 (no damping),
// rolling about z in opposite senses (pure rolling: no tangential slip
// since (c omega_i + c omega_j) x e_n = 0 for omega_j = -omega_i).
// By hand: Y* = 2.6666667e7, R* = 0.1925 mm, sqrt(R* dn) = 1.96214e-5,
// k_n = (4/3) Y* sqrt(R* dn), F_n = k_n dn.
const scalar R = 0.385e-3;
const scalar dn = 2e-6;
const scalar muR = 0.1;
const scalar Rstar = R/2;
const scalar kn = (4.0/3.0)*(5e7/(2*0.9375))*std::sqrt(Rstar*dn);
const scalar Fn = kn*dn;

contactGeometry rollingPair(const scalar omega)
{
    contactGeometry g(restingPair(R, R, dn));
    g.omegaI = vector(0, 0, omega);
    g.omegaJ = vector(0, 0, -omega);
    return g;
}

} // End anonymous namespace


TEST(constantDirectionalTorque, torqueIsCapped)
{
    const contactLaw law
    (
        makeDict
        (
            lawText
            (
                "contactModel hertzMindlin;"
                " rollingResistanceModel constantDirectionalTorque;",
                1.0, 0.5, muR
            )
        )
    );

    for (const scalar omega : {1e-3, 1.0, 1e3})
    {
        law.visit
        (
            [&](const auto& kernel)
            {
                contactHistory h;
                contactForce f;
                kernel.evaluate(law.pair(0, 0), rollingPair(omega), 1e-7, h, f);
                // |T| = mu_r R* F_n whatever the speed, against omega_i
                EXPECT_NEAR(mag(f.rollingTorque), muR*Rstar*Fn, 1e-12*Fn*R);
                EXPECT_LT(f.rollingTorque.z(), 0);
            }
        );
    }
}


TEST(epsd, springThenCap)
{
    const contactLaw law
    (
        makeDict
        (
            lawText
            (
                "contactModel hertzMindlin; rollingResistanceModel epsd;",
                1.0, 0.5, muR
            )
        )
    );

    const scalar omega = 0.1;
    const scalar dt = 1e-6;
    // omega_r = omega_i - omega_j = 2 omega
    const scalar kr = 2.25*kn*muR*muR*Rstar*Rstar;
    const scalar MrMax = muR*Rstar*Fn;
    const label nCap = label(std::ceil(MrMax/(kr*2*omega*dt)));

    law.visit
    (
        [&](const auto& kernel)
        {
            contactHistory h;
            contactForce f;
            for (label n = 1; n <= nCap + 10; ++n)
            {
                kernel.evaluate(law.pair(0, 0), rollingPair(omega), dt, h, f);
                const scalar expected = min(kr*2*omega*dt*n, MrMax);
                ASSERT_NEAR(mag(f.rollingTorque), expected, 1e-9*MrMax)
                    << "step " << n;
                ASSERT_LE(mag(f.rollingTorque), MrMax*(1 + 1e-12));
            }
        }
    );
}


// ************************************************************************* //
