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
    erosionSummary, the erosion monitor's end-of-run reading, on synthetic
    surface-height series with known erosion times: grains frozen for 1 s
    (flat), then a surface dropping at a constant speed (a ramp: a
    symmetric filter leaves a straight line unchanged, and linear
    interpolation reproduces it, so t_e = h_p/speed exactly away from the
    kink at the release), a channel that never erodes, deposition raising
    a channel (paper Fig. 3c), uneven sample times (resampled), a given
    initial height, a channel eroded before the first sample, noise, too
    short a series, and the reference of the 1 mm drop: the unfiltered
    surface before the release, not lifted by the grains raised right
    after it (issue 16).

    Filter: cutoff 10 Hz, sigma_t = 13 ms; the crossing of the ramps is at
    least 0.5 s (38 sigma_t) from the kink, where the filter's effect is
    below round-off.

\*---------------------------------------------------------------------------*/

#include "erosionSummary.H"
#include "erosionSignalAnalysis.H"
#include "error.H"

#undef Log
#include <gtest/gtest.h>

#include <random>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar hp = 1e-3;
const scalar cutoff = 10;
const scalar release = 1;
const wordList names({"Ch1", "Ch2", "Ch3"});

// Height of a surface at h0, frozen until the release, then dropping at
// 'speed' [m/s] (negative: rising)
scalar ramp(const scalar t, const scalar h0, const scalar speed)
{
    return t <= release ? h0 : h0 - speed*(t - release);
}

struct series
{
    scalarList t;
    List<scalarList> h;
};

// 3 s sampled every dt: Ch1 drops at 1 mm/s (t_e = 1 s), Ch2 is flat
// (never erodes), Ch3 rises at 0.2 mm/s (deposition)
series threeChannels(const scalar dt, const scalar jitter = 0)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    const label n = label(std::round(3/dt)) + 1;
    series s;
    s.t.setSize(n);
    s.h.setSize(3, scalarList(n));
    forAll(s.t, j)
    {
        s.t[j] = j*dt + (j > 0 && j < n - 1 ? u(gen)*dt : 0);
        s.h[0][j] = ramp(s.t[j], 1e-3, 1e-3);
        s.h[1][j] = ramp(s.t[j], 1e-3, 0);
        s.h[2][j] = ramp(s.t[j], 1e-3, -0.2e-3);
    }
    return s;
}

}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(erosionSummary, rampFlatAndDeposition)
{
    const series s(threeChannels(1e-3));
    const erosionSummary sum
    (
        s.t, s.h, scalarList(3, 1e-3), release, cutoff, hp, names
    );

    ASSERT_TRUE(sum.valid());
    EXPECT_EQ(sum.nSamples(), 2001);            // t = 1 .. 3 s
    EXPECT_NEAR(sum.duration(), 2, 1e-12);

    // Ch1: h_p/speed = 1 s after the release; 1e-9 s: round-off of the
    // transform and the interpolation of a straight line
    EXPECT_TRUE(sum.eroded(0));
    EXPECT_NEAR(sum.erosionTime(0), 1, 1e-9);

    // Ch2 flat, Ch3 raised by deposition: no erosion, bound = duration
    EXPECT_FALSE(sum.eroded(1));
    EXPECT_FALSE(sum.eroded(2));
    EXPECT_NEAR(sum.erosionTime(1), 2, 1e-12);
    EXPECT_NEAR(sum.erosionTime(2), 2, 1e-12);

    // Rate over the eroded channel only: 1 mm / 1 s = 3600 mm/h
    EXPECT_EQ(sum.nEroded(), 1);
    EXPECT_TRUE(sum.rateResolved());
    EXPECT_NEAR(sum.erosionRate(), 3600, 3600*1e-9);
}


TEST(erosionSummary, meanOverErodedChannels)
{
    // Ch1 1 mm/s (1 s), Ch2 2 mm/s (0.5 s), Ch3 never: mean 0.75 s,
    // rate 1 mm/0.75 s = 4800 mm/h (paper Sec. 3.1: non-eroding channels
    // excluded)
    series s(threeChannels(1e-3));
    forAll(s.t, j)
    {
        s.h[1][j] = ramp(s.t[j], 1e-3, 2e-3);
        s.h[2][j] = ramp(s.t[j], 1e-3, 0);
    }
    const erosionSummary sum
    (
        s.t, s.h, scalarList(3, 1e-3), release, cutoff, hp, names
    );
    EXPECT_EQ(sum.nEroded(), 2);
    EXPECT_NEAR(sum.erosionTime(1), 0.5, 1e-9);
    EXPECT_NEAR(sum.meanErosionTime(), 0.75, 1e-9);
    EXPECT_NEAR(sum.erosionRate(), 4800, 4800*1e-9);
}


TEST(erosionSummary, descentRateOverAllChannels)
{
    // Ch1 erodes at 1 mm/s (t_e = 1 s: 3600 mm/h), Ch2 drops 0.25 mm/s
    // without eroding (0.5 mm in the 2 s: 900 mm/h), Ch3 rises (deposition:
    // no descent, 0): mean (3600 + 900 + 0)/3 = 1500 mm/h
    series s(threeChannels(1e-3));
    forAll(s.t, j)
    {
        s.h[1][j] = ramp(s.t[j], 1e-3, 0.25e-3);
    }

    // Initial heights given: the drops are exact (1e-9: round-off of the
    // erosion time's transform)
    const erosionSummary given
    (
        s.t, s.h, scalarList(3, 1e-3), release, cutoff, hp, names
    );
    EXPECT_NEAR(given.descentRate(), 1500, 1500*1e-9);

    // No initial height given: the reference is the (flat) surface before
    // the release, 1e-3 exactly: the same drops (1e-9)
    const erosionSummary filtered
    (
        s.t, s.h, scalarList(), release, cutoff, hp, names
    );
    EXPECT_NEAR(filtered.descentRate(), 1500, 1500*1e-9);

    // Ch2 at 0.45 mm/s: 0.9 mm in 2 s, still short of h_p: 1620 mm/h, and
    // (3600 + 1620 + 0)/3 = 1740 mm/h
    forAll(s.t, j)
    {
        s.h[1][j] = ramp(s.t[j], 1e-3, 0.45e-3);
    }
    const erosionSummary faster
    (
        s.t, s.h, scalarList(3, 1e-3), release, cutoff, hp, names
    );
    EXPECT_FALSE(faster.eroded(1));
    EXPECT_NEAR(faster.descentRate(), 1740, 1740*1e-9);

    // No analysis: no rate
    const erosionSummary none
    (
        scalarList({0.5}), List<scalarList>(3, scalarList({1e-3})),
        scalarList(), release, cutoff, hp, names
    );
    EXPECT_EQ(none.descentRate(), 0);
}


TEST(erosionSummary, runDescentRateOverTheWholeRun)
{
    // Ch1 drops at 2 mm/s for 0.75 s (1.5 mm, t_e = 0.5 s) and then stays,
    // Ch2 drops 0.25 mm/s without eroding (0.5 mm), Ch3 rises (no
    // descent). Over the whole 2 s run: (1.5 + 0.5 + 0)/3 mm / 2 s =
    // 1200 mm/h, where the descent rate (h_p/t_e for Ch1) is
    // (7200 + 900 + 0)/3 = 2700 mm/h; 1e-9: round-off
    series s(threeChannels(1e-3));
    forAll(s.t, j)
    {
        const scalar t = s.t[j];
        s.h[0][j] =
            t <= release + 0.75
          ? ramp(t, 1e-3, 2e-3)
          : 1e-3 - 1.5e-3;
        s.h[1][j] = ramp(t, 1e-3, 0.25e-3);
    }
    const erosionSummary sum
    (
        s.t, s.h, scalarList(3, 1e-3), release, cutoff, hp, names
    );
    EXPECT_TRUE(sum.eroded(0));
    EXPECT_NEAR(sum.erosionTime(0), 0.5, 1e-9);
    EXPECT_NEAR(sum.descentRate(), 2700, 2700*1e-9);
    EXPECT_NEAR(sum.runDescentRate(), 1200, 1200*1e-9);

    // Not valid: 0, as descentRate
    const erosionSummary none
    (
        scalarList({0.5}), List<scalarList>(3, scalarList({1e-3})),
        scalarList(), release, cutoff, hp, names
    );
    EXPECT_EQ(none.runDescentRate(), 0);
}


TEST(erosionSummary, unevenSamplesAreResampled)
{
    // Sample times jittered by up to 40 % of the step (an adjustable time
    // step): the linear interpolation onto even times reproduces the
    // straight line, so t_e is still 1 s. 1e-6 s: the resampled kink at
    // the release moves by less than a step, 38 sigma_t from the crossing.
    const series s(threeChannels(1e-3, 0.4));
    const erosionSummary sum
    (
        s.t, s.h, scalarList(3, 1e-3), release, cutoff, hp, names
    );
    ASSERT_TRUE(sum.valid());
    EXPECT_NEAR(sum.erosionTime(0), 1, 1e-6);
    EXPECT_FALSE(sum.eroded(1));
}


TEST(erosionSummary, resampleIsLinearInterpolation)
{
    const scalarList t({0, 1, 3});
    const scalarList y({0, 2, 0});
    const scalarList r
    (
        erosionSummary::resample(t, y, scalarList({0, 0.5, 1, 2, 3}))
    );
    EXPECT_DOUBLE_EQ(r[0], 0);
    EXPECT_DOUBLE_EQ(r[1], 1);
    EXPECT_DOUBLE_EQ(r[2], 2);
    EXPECT_DOUBLE_EQ(r[3], 1);
    EXPECT_DOUBLE_EQ(r[4], 0);
}


TEST(erosionSummary, givenInitialHeight)
{
    // The initial height given 0.2 mm above the first sample of Ch1 (the
    // surface had settled before the monitor started): the surface must
    // drop 0.8 mm more, t_e = 0.8 s. Ch2 given 1.5 mm above its (flat)
    // signal: eroded by the first sample, t_e = 0. Ch3 given as its
    // first sample: flat, no erosion.
    series s(threeChannels(1e-3));
    forAll(s.t, j)
    {
        s.h[2][j] = ramp(s.t[j], 1e-3, 0);
    }
    const scalarList h0({1.2e-3, 2.5e-3, 1e-3});
    const erosionSummary sum(s.t, s.h, h0, release, cutoff, hp, names);

    EXPECT_TRUE(sum.eroded(0));
    EXPECT_NEAR(sum.erosionTime(0), 0.8, 1e-9);
    EXPECT_TRUE(sum.eroded(1));
    EXPECT_EQ(sum.erosionTime(1), 0);
    EXPECT_FALSE(sum.eroded(2));
    EXPECT_NEAR(sum.meanErosionTime(), 0.4, 1e-9);
    EXPECT_TRUE(sum.rateResolved());
}


TEST(erosionSummary, erodedBeforeTheFirstSampleOnly)
{
    // Only a channel eroded at the start: the rate is not resolved, only
    // bounded below by h_p per sample spacing (1 mm/1 ms = 3.6e6 mm/h)
    series s(threeChannels(1e-3));
    forAll(s.t, j)
    {
        s.h[0][j] = ramp(s.t[j], 1e-3, 0);
    }
    const erosionSummary sum
    (
        s.t, s.h, scalarList({2.5e-3, 1e-3, 1e-3}), release, cutoff, hp,
        names
    );
    EXPECT_EQ(sum.nEroded(), 1);
    EXPECT_FALSE(sum.rateResolved());
    EXPECT_THROW(sum.erosionRate(), Foam::error);
    EXPECT_NEAR(sum.erosionRateLowerBound(), 3.6e6, 1);
}


TEST(erosionSummary, noErosionGivesBounds)
{
    series s(threeChannels(1e-3));
    forAll(s.t, j)
    {
        s.h[0][j] = ramp(s.t[j], 1e-3, 0.4e-3);   // 0.8 mm in 2 s: short
    }
    const erosionSummary sum
    (
        s.t, s.h, scalarList(3, 1e-3), release, cutoff, hp, names
    );
    EXPECT_EQ(sum.nEroded(), 0);
    EXPECT_FALSE(sum.rateResolved());
    EXPECT_NEAR(sum.erosionTime(0), 2, 1e-12);
    // h_p/duration = 1 mm/2 s = 1800 mm/h
    EXPECT_NEAR(sum.erosionRateUpperBound(), 1800, 1e-9);
}


TEST(erosionSummary, noisyRamp)
{
    // Ch1 ramp at 1 mm/s plus white noise sigma = 0.05 mm every 1 ms. The
    // Gaussian filter leaves a noise of sigma*sqrt(dt/(2 sqrt(pi)
    // sigma_t)) = 0.05*0.146 = 0.0073 mm, i.e. 7.3 ms of crossing time at
    // 1 mm/s; tolerance 4 sigma = 30 ms, for several seeds.
    const scalar sigmaT = erosionSignalAnalysis::filterSigma(cutoff);
    const scalar noise = 0.05e-3;
    const scalar tol =
        4*noise*std::sqrt(1e-3/(2*std::sqrt(M_PI)*sigmaT))/1e-3;
    EXPECT_NEAR(tol, 0.029, 0.002);

    for (const unsigned seed : {1u, 2u, 3u, 4u})
    {
        std::mt19937 gen(seed);
        std::normal_distribution<double> n(0, noise);
        series s(threeChannels(1e-3));
        forAll(s.t, j)
        {
            s.h[0][j] += n(gen);
        }
        const erosionSummary sum
        (
            s.t, s.h, scalarList(3, 1e-3), 0, cutoff, hp, names
        );
        ASSERT_TRUE(sum.eroded(0));
        // From t = 0: 1 s frozen + 1 s of ramp
        EXPECT_NEAR(sum.erosionTime(0), 2, tol) << "seed " << seed;

        // No initial height given, erosion from the release: the
        // reference is the mean of the 1001 unfiltered samples before it,
        // whose noise, noise/sqrt(1001) = 1.6 um (1.6 ms at 1 mm/s), adds
        // to the crossing's: 4 sigma of both
        const erosionSummary sumF
        (
            s.t, s.h, scalarList(), release, cutoff, hp, names
        );
        ASSERT_TRUE(sumF.eroded(0));
        EXPECT_EQ(sumF.nReferenceSamples(), 1001);
        EXPECT_NEAR
        (
            sumF.erosionTime(0),
            1,
            std::sqrt(sqr(tol) + sqr(4*noise/std::sqrt(1001.0)/1e-3))
        )   << "seed " << seed;
    }
}


TEST(erosionSummary, tooFewSamples)
{
    const series s(threeChannels(0.1));
    const erosionSummary sum
    (
        s.t, s.h, scalarList(3, 1e-3), 2.95, cutoff, hp, names
    );
    EXPECT_FALSE(sum.valid());
    EXPECT_LT(sum.nSamples(), 2);
}


// The reference of the 1 mm drop (issue 16; PROTOCOL.md Sec. 5): a series
// as the EFA tutorial's, sampled every CFD step dt = 0.5 ms, the grains
// frozen until the release at 0.02 s (flat at h0), then the grains lifted
// over the windows right after the release (the surface 1 mm higher for
// 20 samples, 10 ms, as CC4 at 0.47 m/s: 1.3 -> 2.3 mm), then
//  - Ch1: back to h0 and a slow descent of 0.9 mm over 0.5 s, then still:
//    never 1 mm below the surface before the release: not eroded;
//  - Ch2: back to h0 and a descent at 2 mm/s to 1.5 mm below h0: 1 mm
//    below h0 at t = 0.03 + 0.5 s, i.e. t_e = 0.51 s after the release;
//  - Ch3: flat (no lift): not eroded.
// The reference is the unfiltered height before the release; a reference
// taken from the filtered signal at the release (the old reading: the
// centred filter mixes in the lifted samples, about +0.56 mm here) counts
// Ch1 as eroded and puts Ch2's crossing at about 0.23 s. Tolerance of
// t_e: one sample interval (the crossing is picked between two samples;
// the filter leaves the straight descent unchanged 38 sigma_t from the
// lift and 19 sigma_t from the kink at its bottom).
TEST(erosionSummary, liftAfterTheReleaseIsNotErosion)
{
    const scalar dt = 5e-4;
    const scalar t0 = 0.02;         // release (frozenUntil of the tutorial)
    const scalar tLift = 0.03;      // end of the lift
    const scalar h0 = 1.3e-3;
    const label n = label(std::round(1.02/dt)) + 1;

    scalarList t(n);
    List<scalarList> h(3, scalarList(n));
    forAll(t, j)
    {
        t[j] = j*dt;
        const bool lifted = t[j] > t0 + 0.1*dt && t[j] <= tLift + 0.1*dt;
        const scalar s = max(t[j] - tLift, scalar(0));
        h[0][j] = lifted ? h0 + 1e-3 : h0 - min(0.9e-3*s/0.5, 0.9e-3);
        h[1][j] = lifted ? h0 + 1e-3 : h0 - min(2e-3*s, 1.5e-3);
        h[2][j] = h0;
    }

    // The monitor's reading: no initial height given
    const erosionSummary sum(t, h, scalarList(), t0, cutoff, hp, names);
    ASSERT_TRUE(sum.valid());
    EXPECT_FALSE(sum.eroded(0)) << "erosion time " << sum.erosionTime(0);
    EXPECT_TRUE(sum.eroded(1));
    EXPECT_NEAR(sum.erosionTime(1), tLift - t0 + 0.5, dt);
    EXPECT_FALSE(sum.eroded(2));
    EXPECT_EQ(sum.nEroded(), 1);

    // The drop of the whole run from the surface before the release:
    // Ch1 0.9 mm, Ch2 1.5 mm, Ch3 0 over 1 s: (0.9 + 1.5 + 0)/3 mm/s =
    // 2880 mm/h (1e-9: round-off)
    EXPECT_NEAR(sum.runDescentRate(), 2880, 2880*1e-9);
}


// The reference height itself (the one function of the summary and of
// stopWhenEroded): the mean of the unfiltered samples at or before the
// release over referenceTime, the first sample without any
TEST(erosionSummary, referenceHeightBeforeTheRelease)
{
    // 0, 0.1, ..., 1 s: h = t mm (a settling surface), release at 0.5 s
    scalarList t(11);
    scalarList h(11);
    forAll(t, j)
    {
        t[j] = 0.1*j;
        h[j] = 1e-3*t[j];
    }
    label n = -1;

    // All samples up to the release: mean of 0 .. 0.5 mm = 0.25 mm
    EXPECT_NEAR
    (
        erosionSummary::referenceHeight(t, h, 0.5, GREAT, n), 0.25e-3, 1e-15
    );
    EXPECT_EQ(n, 6);

    // The last 0.2 s: 0.3, 0.4, 0.5 mm, mean 0.4 mm
    EXPECT_NEAR
    (
        erosionSummary::referenceHeight(t, h, 0.5, 0.2, n), 0.4e-3, 1e-15
    );
    EXPECT_EQ(n, 3);

    // The sample at the release only
    EXPECT_NEAR
    (
        erosionSummary::referenceHeight(t, h, 0.5, 0, n), 0.5e-3, 1e-15
    );
    EXPECT_EQ(n, 1);

    // No sample before: the first (0.3 mm, the series from 0.3 s)
    const scalarList tLate(SubList<scalar>(t, 8, 3));
    const scalarList hLate(SubList<scalar>(h, 8, 3));
    EXPECT_NEAR
    (
        erosionSummary::referenceHeight(tLate, hLate, 0.2, GREAT, n),
        0.3e-3,
        1e-15
    );
    EXPECT_EQ(n, 1);

    // The summary uses it: referenceTime 0.2 s
    List<scalarList> hs(3, h);
    const erosionSummary sum(t, hs, scalarList(), 0.5, 0, hp, names, 0.2);
    EXPECT_NEAR(sum.referenceHeight(0), 0.4e-3, 1e-15);
    EXPECT_EQ(sum.nReferenceSamples(), 3);
}


// ************************************************************************* //
