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
    The history tangential spring: a sphere pressed on a wall with a fixed
    overlap and dragged tangentially at constant speed starts to slide
    exactly when k_t |xi| exceeds mu F_n, and then carries mu F_n.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(tangentialHistory, slidingStartsAtCoulombLimit)
{
    // e = 1: no damping, so F_t = -k_t xi exactly while sticking
    const scalar mu = 0.4;
    const contactLaw law
    (
        makeDict(lawText("contactModel hertzMindlin;", 1.0, mu))
    );
    const label sand = law.materials().index("sand");
    const label wall = law.materials().index("wall");

    const scalar R = 0.385e-3;
    const scalar dn = 2e-6;
    const scalar vSlide = 1e-3;
    const scalar dt = 1e-7;

    contactGeometry g(restingOnWall(R, dn));
    g.relativeVelocity = vector(vSlide, 0, 0);

    // By hand: Y* = 1/2.33e-8 = 4.2918455e7, G* = 1/1.096e-7 = 9.1240876e6
    // (see contactMaterialsTest); sqrt(R dn) = sqrt(7.7e-10) = 2.7749e-5
    // F_n = (4/3) Y* sqrt(R dn) dn, k_t = 8 G* sqrt(R dn)
    const scalar sqrtRd = std::sqrt(R*dn);
    const scalar Fn = (4.0/3.0)*(1/2.33e-8)*sqrtRd*dn;
    const scalar kt = 8*(1/1.096e-7)*sqrtRd;
    // Slides at the first step n with k_t n v dt > mu F_n
    const label nSlide = label(std::floor(mu*Fn/(kt*vSlide*dt))) + 1;

    law.visit
    (
        [&](const auto& kernel)
        {
            contactHistory h;
            contactForce f;
            for (label n = 1; n <= nSlide + 5; ++n)
            {
                kernel.evaluate(law.pair(sand, wall), g, dt, h, f);

                // The normal force is the Hertz force (round-off)
                ASSERT_NEAR(f.normalForce, Fn, 1e-12*Fn);

                if (n < nSlide)
                {
                    ASSERT_FALSE(f.sliding) << "step " << n;
                    // Sticking: |F_t| = k_t n v dt, below mu F_n
                    ASSERT_NEAR
                    (
                        mag(f.tangentialForce), kt*n*vSlide*dt,
                        1e-9*mu*Fn
                    );
                }
                else
                {
                    ASSERT_TRUE(f.sliding) << "step " << n;
                    // Sliding: exactly mu F_n, opposing the motion
                    ASSERT_NEAR(mag(f.tangentialForce), mu*Fn, 1e-12*mu*Fn);
                    ASSERT_LT(f.tangentialForce.x(), 0);
                    // Spring held at the limit: xi = -F_t/k_t
                    ASSERT_NEAR
                    (
                        mag(h.shearDisplacement), mu*Fn/kt, 1e-12*mu*Fn/kt
                    );
                }
            }
        }
    );
}


TEST(tangentialHistory, springClearedWhenContactOpens)
{
    const contactLaw law(makeDict(lawText("contactModel hertzMindlin;")));
    contactGeometry g(restingOnWall(0.385e-3, 1e-6));
    g.relativeVelocity = vector(1e-3, 0, 0);

    law.visit
    (
        [&](const auto& kernel)
        {
            contactHistory h;
            contactForce f;
            kernel.evaluate(law.pair(0, 1), g, 1e-6, h, f);
            EXPECT_GT(mag(h.shearDisplacement), 0);

            g.overlap = -1e-7;
            kernel.evaluate(law.pair(0, 1), g, 1e-6, h, f);
            EXPECT_EQ(mag(h.shearDisplacement), 0);
            EXPECT_EQ(mag(f.force), 0);
        }
    );
}


// ************************************************************************* //
