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
    micpCementation against the grain-coating geometry computed by hand
    (paper Sec. 4.1: 0.014 mm^2 and 0.49 mN for CC = 4.57 %, D = 0.77 mm),
    the tensile strength switch at CC = 17 %, and the self-consistent chi
    against an integration of two grains to rest.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"
#include "micpCementation.H"
#include "twoParticleContact.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

micpCementation calibrate(const scalar CC)
{
    return micpCementation
    (
        makeDict
        (
            "calciteContent " + std::to_string(CC)
          + "; grainDiameter 0.77e-3;"
        )
    );
}

} // End anonymous namespace


TEST(micpCementation, grainCoatingCC457)
{
    // By hand, CC = 0.0457, R = 0.385 mm, G_s = 2.65, G_c = 2.71:
    // v = 0.0457 2.65/2.71 = 0.0446882
    // t/R = 1.0446882^(1/3) - 1 = 0.0146795  -> t = 5.65162e-6 m
    // a^2 = 2 R t + t^2 = 4.35175e-9 + 3.1941e-11 = 4.38368e-9 m^2
    // A = pi a^2 = 1.37718e-8 m^2 = 0.0138 mm^2   (paper: 0.014 mm^2)
    // F = 35e3 A = 4.82011e-4 N = 0.48 mN         (paper: 0.49 mN)
    // Hand values to 6 digits: 1e-5 relative.
    const micpCementation cal(calibrate(0.0457));
    EXPECT_TRUE
    (
        cal.pattern() == micpCementation::precipitationPattern::grainCoating
    );
    EXPECT_NEAR(cal.coatingThickness(), 5.65162e-6, 1e-5*5.65162e-6);
    EXPECT_NEAR(cal.bondRadius(), std::sqrt(4.38368e-9), 1e-5*6.6209e-5);
    EXPECT_NEAR(cal.bondArea(), 1.37718e-8, 1e-5*1.37718e-8);
    EXPECT_DOUBLE_EQ(cal.tensileStrength(), 35e3);
    EXPECT_NEAR(cal.maxTensileForce(), 4.82011e-4, 1e-5*4.82011e-4);

    // And the paper's rounded values: 0.014 mm^2 and 0.49 mN to the 2
    // significant figures it quotes (+- half a unit of the last digit is
    // 0.0005 mm^2; the force differs by 1.6 %, its 0.49 follows from a
    // rounded area 0.014 mm^2 x 35 kPa)
    EXPECT_NEAR(cal.bondArea()*1e6, 0.014, 0.0005);
    EXPECT_NEAR(35e3*0.014e-6*1e3, 0.49, 1e-12);
}


TEST(micpCementation, grainCoatingCC239)
{
    // By hand, CC = 0.0239: v = 0.0233708; t/R = 0.00773037,
    // t = 2.97619e-6 m; a^2 = 2 R t + t^2 = 2.29167e-9 + 8.858e-12
    // = 2.30053e-9 m^2; A = pi a^2 = 7.22732e-9 m^2;
    // F = 35e3 A = 2.52956e-4 N. 1e-5 relative.
    const micpCementation cal(calibrate(0.0239));
    EXPECT_NEAR(cal.coatingThickness(), 2.97619e-6, 1e-5*2.97619e-6);
    EXPECT_NEAR(cal.bondArea(), 7.22732e-9, 1e-5*7.22732e-9);
    EXPECT_NEAR(cal.maxTensileForce(), 2.52956e-4, 1e-5*2.52956e-4);
}


TEST(micpCementation, tensileStrengthSwitchesAbove17Percent)
{
    // Paper Sec. 4.1: 35 kPa for CC < 17 %, 8 kPa above
    EXPECT_DOUBLE_EQ(calibrate(0.16).tensileStrength(), 35e3);
    EXPECT_DOUBLE_EQ(calibrate(0.18).tensileStrength(), 8e3);
    EXPECT_DOUBLE_EQ(calibrate(0.30).tensileStrength(), 8e3);
    EXPECT_TRUE
    (
        calibrate(0.18).pattern()
     == micpCementation::precipitationPattern::meniscusFilling
    );
    EXPECT_TRUE
    (
        calibrate(0.22).pattern()
     == micpCementation::precipitationPattern::flatTorus
    );

    // The dictionary entries override the defaults
    const micpCementation custom
    (
        makeDict
        (
            "calciteContent 0.1; grainDiameter 0.77e-3;"
            " tensileStrengthBelowTransition 20e3;"
        )
    );
    EXPECT_DOUBLE_EQ(custom.tensileStrength(), 20e3);
}


TEST(micpCementation, contactCementSmallBondLimits)
{
    // Flat torus (exact ring volume) tends to Dvorkin's scheme 1
    // (a/R = 2 (v/(3n))^(1/4)) for small cement volumes: V = pi a^4/(2R)
    // + O(a^6/R^3), so at v = 1e-6 the radii agree to ~1e-3.
    const dictionary common
    (
        makeDict("calciteContent 1e-6; grainDiameter 1e-3;")
    );
    dictionary torusDict(common);
    torusDict.add("precipitationPattern", word("flatTorus"));
    dictionary menDict(common);
    menDict.add("precipitationPattern", word("meniscusFilling"));

    const scalar v = 1e-6*2.65/2.71;
    const scalar aScheme1 = 2*0.5e-3*std::pow(v/(3*9), 0.25);
    EXPECT_NEAR(micpCementation(menDict).bondRadius(), aScheme1, 1e-9*aScheme1);
    EXPECT_NEAR(micpCementation(torusDict).bondRadius(), aScheme1, 1e-3*aScheme1);
}


TEST(micpCementation, selfConsistentChiByIntegration)
{
    // chi chosen so that the SJKR force of two grains at rest equals the
    // maximum tensile force: integrate two grains with that chi to rest
    // and compare their cohesion force with 4.82011e-4 N (hand value of
    // grainCoatingCC457). Settled to 1e-9 of the force: 1e-6 tolerance.
    const scalar R = 0.385e-3;
    const scalar F = 4.82011e-4;
    const scalar Ystar = 5e7/(2*0.9375);
    const scalar chi =
        micpCementation::selfConsistentCohesionEnergyDensity(F, Ystar, R, R);

    const contactLaw law
    (
        makeDict
        (
            lawText
            (
                "contactModel hertzMindlin; cohesionModel sjkr;",
                0.5, 0.5, 0, chi
            )
        )
    );
    const twoParticleContact pair(law, 0, 0, R, R, sphereMass(R), sphereMass(R));
    const twoParticleContact::restResult res = pair.settle(1e-7, 1e-8, 0.1);

    ASSERT_TRUE(res.converged);
    EXPECT_NEAR(res.cohesionForce, F, 1e-6*F);
}


TEST(micpCementation, badInputIsFatal)
{
    EXPECT_THROW
    (
        micpCementation(makeDict("calciteContent 1.5; grainDiameter 1e-3;")),
        Foam::error
    );
    EXPECT_THROW
    (
        micpCementation(makeDict("calciteContent 0.05; grainDiameter -1;")),
        Foam::error
    );
}


// ************************************************************************* //
