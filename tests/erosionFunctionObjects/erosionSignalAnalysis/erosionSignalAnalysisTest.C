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
    erosionSignalAnalysis on synthetic surface-height signals whose erosion
    times follow analytically: steps (the Gaussian filter's step response is
    an error function), ramps (a symmetric filter leaves a straight line
    unchanged), noise (the filtered noise level follows from the filter),
    a channel that never erodes, deposition raising a channel (paper
    Fig. 3c), and the erosion rate of paper Sec. 3.1.

    Signals: 20 s sampled every 0.01 s, cutoff 1 Hz (filter sigma_t =
    sqrt(ln 2)/(2 pi) = 0.1325 s = 13 samples), initial height 0.

\*---------------------------------------------------------------------------*/

#include "erosionSignalAnalysis.H"
#include "error.H"
#include "mathematicalConstants.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar dt = 0.01;
const label nSamples = 2001;
const scalar cutoff = 1.0;
const scalar hp = 1e-3;

scalarList sampleTimes()
{
    scalarList t(nSamples);
    forAll(t, j)
    {
        t[j] = j*dt;
    }
    return t;
}

// Standard normal quantile by bisection on erf (independent of the code)
scalar normalQuantile(const scalar p)
{
    scalar lo = -10, hi = 10;
    for (int i = 0; i < 200; ++i)
    {
        const scalar mid = 0.5*(lo + hi);
        (0.5*std::erfc(-mid/std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}

// Ramp down at rate r [m/s] from t0
scalarList ramp(const scalar t0, const scalar r)
{
    const scalarList t(sampleTimes());
    scalarList h(nSamples);
    forAll(t, j)
    {
        h[j] = t[j] > t0 ? -r*(t[j] - t0) : 0;
    }
    return h;
}

}


TEST(erosionSignalAnalysis, filterIsMinus3dBAtCutoff)
{
    // A sine at f_c comes out with amplitude 1/sqrt(2) (the design of the
    // filter), one at 3 f_c with 2^(-9/2) = 0.0442 (H = exp(-ln2/2 * 9)).
    // Checked on the middle half, away from the mirrored ends; sampled
    // 100 times a period, the peak of the samples is within
    // 1 - cos(pi/100) = 5e-4 of the amplitude.
    const scalarList t(sampleTimes());
    for (const scalar f : {1.0, 3.0})
    {
        scalarList h(nSamples);
        forAll(t, j)
        {
            h[j] = 1e-3*std::sin(constant::mathematical::twoPi*f*t[j]);
        }
        const erosionSignalAnalysis a(t, List<scalarList>(1, h), cutoff);
        scalar peak = 0;
        for (label j = nSamples/4; j < 3*nSamples/4; ++j)
        {
            peak = max(peak, mag(a.filtered(0)[j]));
        }
        const scalar expected = 1e-3*std::exp(-0.5*std::log(2.0)*f*f);
        EXPECT_NEAR(peak, expected, 1e-3*expected + 5e-4*1e-3) << f;
    }
}


TEST(erosionSignalAnalysis, stepsGiveErrorFunctionCrossings)
{
    // A sampled step of depth D between samples J-1 and J: the symmetric,
    // unit-sum filter gives f[J-1-m] + f[J+m] = -D, so for D = 2 mm the
    // 1 mm crossing is at the midpoint (J - 1/2) dt to round-off. For
    // D = 3 mm the crossing is where Phi((t - t_s)/sigma) = 1/3; the
    // sampled sum differs from the integral by the midpoint rule's
    // dt^2/(24 sigma) |x| ~ 1.4e-5 s: tolerance 1e-4 s.
    const scalarList t(sampleTimes());
    const label J = 500;
    const scalar ts = (J - 0.5)*dt;
    const scalar sigma = erosionSignalAnalysis::filterSigma(cutoff);
    EXPECT_NEAR(sigma, std::sqrt(std::log(2.0))/constant::mathematical::twoPi, 1e-15);

    List<scalarList> h(2, scalarList(nSamples, Zero));
    for (label j = J; j < nSamples; ++j)
    {
        h[0][j] = -2e-3;
        h[1][j] = -3e-3;
    }
    const erosionSignalAnalysis a(t, h, cutoff);
    ASSERT_TRUE(a.eroded(0));
    ASSERT_TRUE(a.eroded(1));
    EXPECT_NEAR(a.erosionTime(0), ts, 1e-9);
    EXPECT_NEAR(a.erosionTime(1), ts + sigma*normalQuantile(1.0/3.0), 1e-4);
    EXPECT_EQ(a.names()[0], "Ch1");
    EXPECT_EQ(a.names()[1], "Ch2");
}


TEST(erosionSignalAnalysis, rampCrossesAtOneMillimetre)
{
    // Ramp 0.2 mm/s from 2 s: the drop is 1 mm at 7 s; 5 s = 38 sigma
    // after the kink the filtered ramp is the ramp (a symmetric kernel
    // keeps straight lines): exact but for round-off.
    const erosionSignalAnalysis a
    (
        sampleTimes(), List<scalarList>(1, ramp(2, 0.2e-3)), cutoff
    );
    ASSERT_TRUE(a.eroded(0));
    EXPECT_NEAR(a.erosionTime(0), 7.0, 1e-9);
}


TEST(erosionSignalAnalysis, noisyRampNeedsTheFilter)
{
    // Ramp of the previous test plus white noise of 0.2 mm. Filtered, the
    // noise is 0.2 mm sqrt(dt/(2 sqrt(pi) sigma)) = 0.029 mm, and twice
    // that variance at the mirrored first sample (the initial height), so
    // the crossing time scatters by sqrt(0.029^2 + 0.041^2)/0.2 = 0.25 s:
    // tolerance 4 of these, 1 s. Unfiltered, some of the ~200 samples
    // whose drop is within 2 noise levels of 1 mm cross early: the raw
    // reading is more than 1 s early.
    std::mt19937 gen(7);
    std::normal_distribution<double> noise(0, 0.2e-3);
    scalarList h(ramp(2, 0.2e-3));
    for (scalar& x : h)
    {
        x += noise(gen);
    }

    const erosionSignalAnalysis filteredA
    (
        sampleTimes(), List<scalarList>(1, h), cutoff
    );
    ASSERT_TRUE(filteredA.eroded(0));
    EXPECT_NEAR(filteredA.erosionTime(0), 7.0, 1.0);

    const erosionSignalAnalysis raw(sampleTimes(), List<scalarList>(1, h), 0);
    ASSERT_TRUE(raw.eroded(0));
    EXPECT_LT(raw.erosionTime(0), 6.0);
}


TEST(erosionSignalAnalysis, channelThatNeverErodes)
{
    // Flat surface plus 0.2 mm noise: filtered noise 0.03 mm, 33 of its
    // standard deviations below 1 mm: no erosion, time > 20 s.
    std::mt19937 gen(11);
    std::normal_distribution<double> noise(0, 0.2e-3);
    scalarList h(nSamples);
    for (scalar& x : h)
    {
        x = noise(gen);
    }
    const erosionSignalAnalysis a(sampleTimes(), List<scalarList>(1, h), cutoff);
    EXPECT_FALSE(a.eroded(0));
    EXPECT_EQ(a.nEroded(), 0);
    EXPECT_DOUBLE_EQ(a.erosionTimeLowerBound(), 20.0);
    EXPECT_THROW(a.erosionTime(0), Foam::error);
    EXPECT_THROW(a.erosionRate(), Foam::error);
    // 1 mm in more than 20 s: less than 1/20 mm/s = 180 mm/h
    EXPECT_NEAR(a.erosionRateUpperBound(), 180.0, 1e-10);
}


TEST(erosionSignalAnalysis, depositionRaisesAChannel)
{
    // Paper Fig. 3c: Ch3 rises by deposition. Channel 1 rises 0.5 mm
    // between 3 and 6 s and stays: no erosion. Channel 2 rises 0.5 mm
    // between 1 and 3 s, then falls linearly from +0.5 mm at 5 s to
    // -2 mm at 15 s: 1 mm below the initial height at
    // 5 + 10 (0.5 + 1)/2.5 = 11 s, 6 s (45 sigma) from any kink: exact.
    const scalarList t(sampleTimes());
    List<scalarList> h(2, scalarList(nSamples, Zero));
    forAll(t, j)
    {
        const scalar tj = t[j];
        h[0][j] = 0.5e-3*min(max((tj - 3)/3, 0.0), 1.0);
        h[1][j] =
            tj < 5
          ? 0.5e-3*min(max((tj - 1)/2, 0.0), 1.0)
          : 0.5e-3 - 2.5e-3*min((tj - 5)/10, 1.0);
    }
    const erosionSignalAnalysis a(t, h, cutoff);
    EXPECT_FALSE(a.eroded(0));
    ASSERT_TRUE(a.eroded(1));
    EXPECT_NEAR(a.erosionTime(1), 11.0, 1e-9);
}


TEST(erosionSignalAnalysis, erosionRateAveragesErodedChannels)
{
    // Paper Sec. 3.1: z' = 1 mm / mean erosion time of the channels that
    // eroded. Ch1: step of 2 mm (t = 4.995 s, see above), Ch2: ramp
    // (7 s), Ch3: none. z' = 1 mm/5.9975 s = 3600/5.9975 mm/h.
    const scalarList t(sampleTimes());
    List<scalarList> h(3, scalarList(nSamples, Zero));
    for (label j = 500; j < nSamples; ++j)
    {
        h[0][j] = -2e-3;
    }
    h[1] = ramp(2, 0.2e-3);

    const erosionSignalAnalysis a(t, h, cutoff, hp);
    EXPECT_EQ(a.nEroded(), 2);
    EXPECT_FALSE(a.eroded(2));
    EXPECT_NEAR(a.meanErosionTime(), 0.5*(4.995 + 7.0), 1e-9);
    EXPECT_NEAR(a.erosionRate(), 3600.0/(0.5*(4.995 + 7.0)), 1e-6);
}


TEST(erosionSignalAnalysis, badInput)
{
    scalarList t(sampleTimes());
    const List<scalarList> h(1, scalarList(nSamples, Zero));
    EXPECT_THROW(erosionSignalAnalysis(t, h, -1), Foam::error);
    EXPECT_THROW
    (
        erosionSignalAnalysis(t, List<scalarList>(1, scalarList(5, Zero)), 1),
        Foam::error
    );
    t[10] += 0.5*dt;
    EXPECT_THROW(erosionSignalAnalysis(t, h, 1), Foam::error);
}


// ************************************************************************* //
