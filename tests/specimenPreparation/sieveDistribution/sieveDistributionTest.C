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
    sieveDistribution against closed forms. With the mass passing P(d)
    linear on a segment [a, b] (mass fraction dP), the mass density there
    is dP/(b - a) and the number density n(d) ~ dP/((b - a) d^3), so
    - number CDF of one segment: F(d) = (a^-2 - d^-2)/(a^-2 - b^-2),
      quantile d(u) = (a^-2 - u (a^-2 - b^-2))^-1/2;
    - mean grain volume: <V> = (pi/6) sum dP / sum dP (a^-2 - b^-2)/(2(b-a));
    - mass median: where P(d) = 1/2.

\*---------------------------------------------------------------------------*/

#include "sieveDistribution.H"
#include "specimenTestCase.H"
#include "mathematicalConstants.H"

#undef Log
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

List<Tuple2<scalar, scalar>> table(std::initializer_list<scalar> v)
{
    List<Tuple2<scalar, scalar>> t(v.size()/2);
    auto it = v.begin();
    for (auto& row : t)
    {
        row.first() = *it++;
        row.second() = *it++;
    }
    return t;
}

//- Closed-form mean volume of a piecewise-linear mass-passing table
//  (specimenTestCase.H)
using specimenTest::closedFormMeanVolume;

} // End anonymous namespace


// One segment 0.6-0.85 mm: the sampled quantile against d(u). The table
// has 400 bins (h = 0.625 um) and is inverted linearly within a bin; for
// the convex F the position error is at most about h^2 (F''/F')/8 =
// 3 h^2/(8 d) = 2.4e-10 m, the midpoint CDF error about h^2/(2 d^2) =
// 5e-7 relative: tolerance 2e-9 m (3e-6 of d)
TEST(sieveDistribution, oneSegmentQuantile)
{
    const scalar a = 0.6e-3, b = 0.85e-3;
    const sieveDistribution s(table({a, 0, b, 1}), dictionary::null);
    EXPECT_NEAR(s.sample(0), a, 1e-15);
    EXPECT_NEAR(s.sample(1), b, 1e-15);
    for (const scalar u : {0.05, 0.25, 0.5, 0.75, 0.95})
    {
        const scalar d = 1/std::sqrt(1/sqr(a) - u*(1/sqr(a) - 1/sqr(b)));
        EXPECT_NEAR(s.sample(u), d, 2e-9) << "u = " << u;
    }
}


// Mean volume and mass median of one segment and of the default Ottawa
// 20/30 table against the closed forms. The mean is a 20000-point
// midpoint quadrature of the tabulated quantile (errors above: < 1e-6
// relative, the quadrature O(1/20000^2)): tolerance 1e-5 relative. The
// mass median is the quadrature point where the mass reaches 1/2: within
// one table bin (0.625 um) of P^-1(1/2)
TEST(sieveDistribution, meanVolumeAndMassMedian)
{
    const scalar a = 0.6e-3, b = 0.85e-3;
    const List<Tuple2<scalar, scalar>> one(table({a, 0, b, 1}));
    const sieveDistribution s1(one, dictionary::null);
    EXPECT_NEAR(s1.meanVolume()/closedFormMeanVolume(one), 1, 1e-5);
    EXPECT_NEAR(s1.d50(), 0.5*(a + b), (b - a)/400);

    const sieveDistribution s2(dictionary::null);   // default table
    const List<Tuple2<scalar, scalar>> ottawa(sieveDistribution::ottawa2030());
    EXPECT_NEAR(s2.meanVolume()/closedFormMeanVolume(ottawa), 1, 1e-5);
    EXPECT_NEAR(s2.d50(), 0.77e-3, (b - a)/400);   // P(0.77 mm) = 0.5
    EXPECT_EQ(s2.dMin(), 0.60e-3);
    EXPECT_EQ(s2.dMax(), 0.85e-3);
}


// Bad tables: one row, decreasing diameters, decreasing passing fractions
TEST(sieveDistribution, badTablesFail)
{
    EXPECT_THROW
    (
        sieveDistribution(table({0.6e-3, 0}), dictionary::null),
        Foam::error
    );
    EXPECT_THROW
    (
        sieveDistribution(table({0.6e-3, 0, 0.5e-3, 1}), dictionary::null),
        Foam::error
    );
    EXPECT_THROW
    (
        sieveDistribution
        (
            table({0.6e-3, 0, 0.7e-3, 0.6, 0.8e-3, 0.5}), dictionary::null
        ),
        Foam::error
    );
}


// ************************************************************************* //
