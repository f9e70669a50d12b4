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
    Heterogeneous, non-healing cementation: bonds only between grains
    touching when cemented, breakage irreversible, healed contacts that
    behave like SJKR when asked, a resting bonded contact carrying exactly
    its bond strength, and reproducible strength distributions.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"
#include "twoParticleContact.H"
#include "cementedBond.H"
#include "bondStrengthDistribution.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

std::string bondLaw(const std::string& healed, const scalar chi = 1e4)
{
    return lawText
    (
        "contactModel hertzMindlin; cohesionModel cementedBond;"
        " cementedBondCoeffs { meanTensileForce 4.8e-4;"
        " distribution lognormal; coefficientOfVariation 0.5; seed 7;"
        " healedCohesion " + healed + "; }",
        0.5, 0.5, 0, chi
    );
}

} // End anonymous namespace


TEST(cementedBond, breakageIsIrreversible)
{
    const contactLaw law(makeDict(bondLaw("none")));
    const auto& bond =
        dynamic_cast<const cohesionModels::cementedBond&>(law.cohesion());

    const scalar R = 0.385e-3;
    contactGeometry g(restingPair(R, R, 1e-6));
    contactHistory h;

    ASSERT_TRUE(bond.cement(law.pair(0, 0), g, 1, 2, h));
    EXPECT_TRUE(h.bond == contactHistory::bondState::intact);
    // Cementing twice does nothing
    EXPECT_FALSE(bond.cement(law.pair(0, 0), g, 1, 2, h));

    law.visit
    (
        [&](const auto& kernel)
        {
            contactForce f;
            kernel.evaluate(law.pair(0, 0), g, 1e-8, h, f);
            EXPECT_LT(f.cohesionForce, 0);

            // Separate: the bond breaks
            contactGeometry gOpen(restingPair(R, R, -1e-7));
            kernel.evaluate(law.pair(0, 0), gOpen, 1e-8, h, f);
            EXPECT_TRUE(h.bond == contactHistory::bondState::broken);

            // Touch again: plain frictional, no cohesion
            kernel.evaluate(law.pair(0, 0), g, 1e-8, h, f);
            EXPECT_EQ(f.cohesionForce, 0);

            // A broken bond cannot be cemented again
            EXPECT_FALSE(bond.cement(law.pair(0, 0), g, 1, 2, h));
            kernel.evaluate(law.pair(0, 0), g, 1e-8, h, f);
            EXPECT_EQ(f.cohesionForce, 0);
        }
    );
}


TEST(cementedBond, notTouchingAtCementationNeverBonds)
{
    const contactLaw law(makeDict(bondLaw("none")));
    const auto& bond =
        dynamic_cast<const cohesionModels::cementedBond&>(law.cohesion());
    contactHistory h;
    EXPECT_FALSE
    (
        bond.cement(law.pair(0, 0), restingPair(0.4e-3, 0.4e-3, -1e-6), 3, 4, h)
    );
    EXPECT_TRUE(h.bond == contactHistory::bondState::none);
}


TEST(cementedBond, healedContactBehavesLikeSjkr)
{
    // Unbonded contact with healedCohesion sjkr: the SJKR force of
    // sjkrTest (hand value -1.168746e-4 N at chi = 1e4, R 0.5/0.3 mm,
    // d_n = 10 um)
    const contactLaw law(makeDict(bondLaw("sjkr", 1e4)));
    law.visit
    (
        [&](const auto& kernel)
        {
            contactHistory h;
            contactForce f;
            kernel.evaluate
            (
                law.pair(0, 0), restingPair(0.5e-3, 0.3e-3, 10e-6), 1e-8, h, f
            );
            EXPECT_NEAR(f.cohesionForce, -1.168746e-4, 1e-6*1.168746e-4);
        }
    );
}


TEST(cementedBond, restingBondCarriesItsStrength)
{
    // The bond's chi is chosen so that the SJKR force at rest equals the
    // bond strength F_b: integrate the pair to rest and compare the
    // cohesion force with F_b (the model's own draw, a model input here).
    const contactLaw law(makeDict(bondLaw("none")));
    const auto& bond =
        dynamic_cast<const cohesionModels::cementedBond&>(law.cohesion());

    const scalar R = 0.385e-3;
    const scalar Fb = bond.bondStrength(11, 12);

    // The resting overlap of a Hertz contact carrying F_b:
    // d = (3 F_b/(4 Y* sqrt(R*)))^(2/3) (Johnson 1985 Eq. 4.22)
    const scalar Ystar = 5e7/(2*0.9375);
    const scalar dEq = std::pow(3*Fb/(4*Ystar*std::sqrt(R/2)), 2.0/3.0);

    contactHistory h;
    ASSERT_TRUE(bond.cement(law.pair(0, 0), restingPair(R, R, dEq), 11, 12, h));

    // Settle from a smaller overlap with the bond already made (by hand:
    // the kernel with this history)
    const scalar m = sphereMass(R);
    scalar x = 2*R - 0.5*dEq;
    scalar v = 0;         // velocity of i; j mirrors it
    const scalar dt = 1e-8;
    scalar Fcoh = 0;
    law.visit
    (
        [&](const auto& kernel)
        {
            contactForce f;
            for (label n = 0; n < 2000000; ++n)
            {
                contactGeometry g(restingPair(R, R, 2*R - x));
                g.relativeVelocity = vector(2*v, 0, 0);
                kernel.evaluate(law.pair(0, 0), g, dt, h, f);
                // symmetric pair: i moves by half the relative motion
                v += dt*f.force.x()/m;
                x += 2*dt*v;
                Fcoh = -f.cohesionForce;
            }
        }
    );
    ASSERT_TRUE(h.bond == contactHistory::bondState::intact);
    // 2e-2 s of damped oscillation (e = 0.5, period ~ 1e-5 s): at rest to
    // round-off; 1e-6 relative
    EXPECT_NEAR(Fcoh, Fb, 1e-6*Fb);
}


TEST(bondStrengthDistribution, reproducibleAndMoments)
{
    const bondStrengthDistribution logn
    (
        makeDict
        (
            "distribution lognormal; coefficientOfVariation 0.5; seed 3;"
        )
    );

    // Same seed and pair: same draw, in either order of the ids
    EXPECT_EQ(logn.sample(5, 9), logn.sample(9, 5));
    const bondStrengthDistribution again
    (
        makeDict
        (
            "distribution lognormal; coefficientOfVariation 0.5; seed 3;"
        )
    );
    EXPECT_EQ(logn.sample(5, 9), again.sample(5, 9));

    // Sample moments over 40000 pairs: mean 1, CoV 0.5 by construction.
    // Standard error of the mean 0.5/200 = 0.0025, of the standard
    // deviation ~ 0.5 sqrt((kurtosis-1)/4N) ~ 0.006 for this lognormal:
    // 4-sigma tolerances 0.01 and 0.025.
    const label N = 40000;
    scalar sum = 0;
    scalar sum2 = 0;
    for (label i = 0; i < N; ++i)
    {
        const scalar s = logn.sample(i, i + 1);
        sum += s;
        sum2 += s*s;
    }
    const scalar mean = sum/N;
    const scalar sd = std::sqrt(sum2/N - mean*mean);
    EXPECT_NEAR(mean, 1, 0.01);
    EXPECT_NEAR(sd/mean, 0.5, 0.025);

    // Uniform with CoV 0.2: inside [1 - 0.2 sqrt 3, 1 + 0.2 sqrt 3]
    const bondStrengthDistribution unif
    (
        makeDict("distribution uniform; coefficientOfVariation 0.2;")
    );
    for (label i = 0; i < 1000; ++i)
    {
        const scalar s = unif.sample(i, 2*i + 1);
        EXPECT_GE(s, 1 - 0.2*std::sqrt(3.0));
        EXPECT_LE(s, 1 + 0.2*std::sqrt(3.0));
    }

    // Table: only the listed values
    const bondStrengthDistribution tab
    (
        makeDict("distribution table; table ((0.5 1) (1.5 1));")
    );
    for (label i = 0; i < 100; ++i)
    {
        const scalar s = tab.sample(i, i + 7);
        EXPECT_TRUE(s == 0.5 || s == 1.5);
    }
}


// ************************************************************************* //
