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


namespace
{

//- Drag a cohesive pair at its SJKR equilibrium tangentially at constant
//  speed; return the first step at which it slides (0: never in nSteps)
//  and the tangential force of the last sticking step
label firstSlidingStep
(
    const bool tangentialReduce,
    const scalar mu,
    const scalar R,
    const scalar chi,
    const scalar vSlide,
    const scalar dt,
    const label nSteps,
    scalar& FtLastStick,
    scalar& FnTotal
)
{
    const contactLaw law
    (
        makeDict
        (
            lawText
            (
                "contactModel hertzMindlin; cohesionModel sjkr;"
                " tangentialReduce "
              + std::string(tangentialReduce ? "true" : "false") + ";",
                1.0, mu, 0, chi
            )
        )
    );
    const label sand = law.materials().index("sand");

    contactGeometry g(restingPair(R, R, sjkrEquilibriumOverlap(R, chi)));
    g.relativeVelocity = vector(0, vSlide, 0);

    label nSlide = 0;
    FtLastStick = 0;
    law.visit
    (
        [&](const auto& kernel)
        {
            contactHistory h;
            contactForce f;
            for (label n = 1; n <= nSteps && !nSlide; ++n)
            {
                kernel.evaluate(law.pair(sand, sand), g, dt, h, f);
                FnTotal = f.normalForce;
                if (f.sliding)
                {
                    nSlide = n;
                }
                else
                {
                    FtLastStick = mag(f.tangentialForce);
                }
            }
        }
    );
    return nSlide;
}

} // End anonymous namespace


TEST(tangentialHistory, cohesivePairAtRestSticksWithHertzFriction)
{
    // Two equal sand grains (D = 0.77 mm) bonded by SJKR at their
    // equilibrium, where the net normal force is zero. LIGGGHTS 3.8
    // (tangential_reduce off, its default) caps the friction at mu times
    // the Hertz force alone, computed here by hand:
    //   F_H = (4/3) Y* sqrt(R/2) d^(3/2),  k_t = 8 G* sqrt(R d/2),
    //   Y* = 5e7/(2 0.9375), G* = 5e7/(4 1.75 1.25) (sand-sand, e = 1).
    // Dragged at v, the pair sticks while k_t n v dt <= mu F_H and slides
    // at the first step beyond; with the cohesion in the limit (the bug
    // this test guards against), mu |F_n| = 0 and it slides at once.
    const scalar R = 0.385e-3;
    const scalar chi = 4e5;     // the selfConsistent CC4 chi (README)
    const scalar mu = 0.5;
    const scalar v = 1e-3;
    const scalar dt = 1e-8;

    const scalar d = sjkrEquilibriumOverlap(R, chi);
    const scalar Ystar = 5e7/(2*0.9375);
    const scalar Gstar = 5e7/(4*1.75*1.25);
    const scalar FH = (4.0/3.0)*Ystar*std::sqrt(R/2)*std::pow(d, 1.5);
    const scalar kt = 8*Gstar*std::sqrt(R*d/2);
    const label nExpected = label(std::floor(mu*FH/(kt*v*dt))) + 1;
    ASSERT_GT(nExpected, 10) << "the drag must take several steps";

    scalar FtStick = 0, Fn = 0;
    const label nSlide =
        firstSlidingStep(false, mu, R, chi, v, dt, 10*nExpected, FtStick, Fn);

    // The net normal force is zero to the bisection's round-off
    EXPECT_LT(mag(Fn), 1e-9*FH);
    // Sliding starts at the step of the Hertz Coulomb limit (exact
    // integer); the last sticking force is within one step of mu F_H
    EXPECT_EQ(nSlide, nExpected);
    EXPECT_LE(FtStick, mu*FH*(1 + 1e-12));
    EXPECT_GT(FtStick, mu*FH - kt*v*dt*(1 + 1e-9));
}


TEST(tangentialHistory, tangentialReduceOnSlidesAtOnce)
{
    // The same pair with tangentialReduce true: the limit is mu |F_n| of
    // the total normal force (cohesion included), zero at the equilibrium,
    // so the first tangential increment already slides.
    const scalar R = 0.385e-3;
    scalar FtStick = 0, Fn = 0;
    const label nSlide =
        firstSlidingStep(true, 0.5, R, 4e5, 1e-3, 1e-8, 1000, FtStick, Fn);
    EXPECT_EQ(nSlide, 1);
}


TEST(tangentialHistory, wallLeverArmIsRadiusLessHalfOverlap)
{
    // A sphere sliding on a wall: the torque of the friction force about
    // its centre has the lever arm R - d_n/2 (LIGGGHTS surface_model_
    // default.h, wall contacts), |T| = (R - d_n/2) |F_t|, exact arithmetic.
    const contactLaw law
    (
        makeDict(lawText("contactModel hertzMindlin;", 1.0, 0.4))
    );
    const scalar R = 0.385e-3;
    const scalar dn = 5e-6;
    contactGeometry g(restingOnWall(R, dn));
    g.relativeVelocity = vector(10, 0, 0);  // slides at the first step

    law.visit
    (
        [&](const auto& kernel)
        {
            contactHistory h;
            contactForce f;
            kernel.evaluate(law.pair(0, 1), g, 1e-6, h, f);
            ASSERT_TRUE(f.sliding);
            EXPECT_NEAR
            (
                mag(f.torqueI), (R - 0.5*dn)*mag(f.tangentialForce),
                1e-12*R*mag(f.tangentialForce)
            );
        }
    );
}


// ************************************************************************* //
