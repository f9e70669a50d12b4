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
    specimenStatistics (the statistics stage) on hand-built packings whose
    void ratio, top surface and wall counts are known by construction.

\*---------------------------------------------------------------------------*/

#include "specimenStatistics.H"
#include "specimenTestCase.H"
#include "mathematicalConstants.H"

#undef Log
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

const scalar pi = constant::mathematical::pi;

//- The test cloud (piston at s = -5 mm, tube radius 3 mm), no grains
autoPtr<demCloud> emptyCloud(const word& caseName)
{
    dictionary dict(specimenTest::specimenDict());
    dict.remove("preparation");
    dict.remove("removal");
    return autoPtr<demCloud>
    (
        new demCloud(specimenTest::scratchTime(caseName), nullptr, dict)
    );
}

} // End anonymous namespace


// A simple cubic lattice of equal grains (d = 0.5 mm, spacing d) of
// nL = 4 layers on the piston, every lattice site whose grain fits in the
// tube (r + d/2 <= R). Every column holding a grain holds a top-layer
// grain, so the mean top surface is exactly zPiston + nL d and the void
// ratio of the cylinder piston - top is
//     e = pi R^2 nL d / (N pi d^3/6) - 1
// (a hand count, independent of the column binning). Tolerance 1e-10:
// the sums are of a few hundred terms in double precision.
TEST(specimenStatistics, voidRatioOfSimpleCubicLattice)
{
    autoPtr<demCloud> cloudPtr(emptyCloud("latticeStatistics"));
    demCloud& cloud = cloudPtr();
    const scalar R = 0.003, d = 0.5e-3, zP = -0.005;
    const label nL = 4;
    label N = 0;
    for (label k = 0; k < nL; ++k)
    for (label i = -6; i <= 6; ++i)
    for (label j = -6; j <= 6; ++j)
    {
        const vector p(i*d, j*d, zP + (k + 0.5)*d);
        if (std::sqrt(sqr(p.x()) + sqr(p.y())) + 0.5*d <= R)
        {
            cloud.addParticle(p, d, 2650);
            ++N;
        }
    }
    ASSERT_GT(N, 4*60);

    const label pistoni = cloud.walls().findWall("piston");
    const specimenStatistics st
    (
        cloud, vector::zero, vector(0, 0, 1), R, d, pistoni, 1000, 0.01
    );
    EXPECT_EQ(st.n, N);
    EXPECT_NEAR(st.zPiston, zP, 1e-15);
    EXPECT_NEAR(st.topMean, zP + nL*d, 1e-15);
    EXPECT_NEAR(st.topMin, zP + nL*d, 1e-15);
    EXPECT_NEAR(st.topMax, zP + nL*d, 1e-15);
    const scalar eHand = pi*sqr(R)*nL*d/(N*pi*pow3(d)/6) - 1;
    EXPECT_NEAR(st.voidRatio, eHand, 1e-10);
    EXPECT_EQ(st.nBelowPiston, 0);
    EXPECT_EQ(st.nOutside, 0);
    EXPECT_EQ(st.maxSpeed, 0);
}


// The wall counts use the cloud's overlap tolerance (1 % of d): a grain
// 2 % of d below the piston or beyond the tube wall is counted, one 0.5 %
// of d inside the tolerance is not
TEST(specimenStatistics, grainsBelowPistonAndOutsideTube)
{
    autoPtr<demCloud> cloudPtr(emptyCloud("wallCounts"));
    demCloud& cloud = cloudPtr();
    const scalar R = 0.003, d = 0.5e-3, zP = -0.005;
    cloud.addParticle(vector(0, 0, zP + 0.5*d - 0.02*d), d, 2650);
    cloud.addParticle(vector(d, 0, zP + 0.5*d - 0.005*d), d, 2650);
    cloud.addParticle(vector(R - 0.5*d + 0.02*d, 0, zP + 3*d), d, 2650);
    cloud.addParticle(vector(0, R - 0.5*d + 0.005*d, zP + 3*d), d, 2650);
    const label pistoni = cloud.walls().findWall("piston");
    const specimenStatistics st
    (
        cloud, vector::zero, vector(0, 0, 1), R, d, pistoni, 1000, 0.01
    );
    EXPECT_EQ(st.nBelowPiston, 1);
    EXPECT_EQ(st.nOutside, 1);
}


// ************************************************************************* //
