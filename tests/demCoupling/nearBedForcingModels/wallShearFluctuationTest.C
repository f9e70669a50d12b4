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
    The near-bed forcing wallShearFluctuation: the process r has the
    prescribed rms and the autocorrelation exp(-s/T) of an Ornstein-Uhlenbeck
    process of integral time scale T (checked against those formulas, with
    tolerances from the sampling error of a record of finite length), T
    from wall units, the drag factor max(0, 1 + r), the same sequence for
    the same seed (another for another seed), the value of a time index the
    same whether reached step by step or directly (a restart by the replay),
    a restart from the written state (bit for bit, nothing replayed), the exposed
    region, and the errors of bad input. 'none' changes nothing.

\*---------------------------------------------------------------------------*/

#include "wallShearFluctuation.H"
#include "noNearBedForcing.H"
#include "IStringStream.H"
#include "OStringStream.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// Water at 20 C [m2/s]
const scalar nu = 1e-6;

dictionary coupling(const string& coeffs)
{
    IStringStream is
    (
        "nearBedForcing wallShearFluctuation;"
        "wallShearFluctuationCoeffs"
        "{ bounds (1.29 0.015 0) (1.31 0.035 0.004); " + coeffs + " }"
    );
    return dictionary(is);
}

autoPtr<nearBedForcingModel> select(const string& entries)
{
    IStringStream is(entries);
    const dictionary dict(is);
    return nearBedForcingModel::New(dict, nu);
}

// A record of n steps of deltaT
scalarList record(wallShearFluctuation& model, const label n, const scalar dt)
{
    scalarList r(n);
    forAll(r, i)
    {
        r[i] = model.fluctuation(i, dt);
    }
    return r;
}

// Sample autocorrelation at lag k
scalar autocorrelation(const scalarList& r, const label k)
{
    scalar mean = 0;
    for (const scalar x : r)
    {
        mean += x;
    }
    mean /= r.size();
    scalar c0 = 0;
    scalar ck = 0;
    forAll(r, i)
    {
        c0 += sqr(r[i] - mean);
        if (i + k < r.size())
        {
            ck += (r[i] - mean)*(r[i + k] - mean);
        }
    }
    return ck/c0;
}

}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// Four records (seeds 0-3) of D = 20,000 T each, sampled at dt = T/10
// (200,000 steps). For an Ornstein-Uhlenbeck process of rms sigma and
// time scale T the sampling errors of one record of length D are (the
// variance of estimates from correlated records, e.g. Bendat & Piersol,
// Random Data):
//   mean:     sigma sqrt(2T/D) = 0.004 (sigma = 0.4)
//   variance: relative sqrt(2T/D) = 1 %, so the rms 0.5 %
//   lag-one correlation a = exp(-dt/T): sd sqrt((1 - a^2)/N) = 9.5e-4,
//             so T = -dt/ln(a) within 11 T sd(a) = 1 %
//   correlation at lag T (Bartlett's formula for an AR(1) sequence):
//             sd 0.0055; at lag 10 T: 0.007
// Twelve seeds of this generator gave a scatter 1.3-1.4 times those
// (rms 0.66 %, T 1.4 %): the standard errors used are 1.4 times the
// formulas', halved by the mean over the four records, and the
// tolerances four of them. A process of the wrong rms (0.3 or 0.5) or
// time scale (0.5 T or 2 T) fails by far (checked: 2 T and 1.25 sigma
// give rms 0.51, T 1.35 s).
TEST(wallShearFluctuation, rmsAndAutocorrelationOfTheProcess)
{
    const scalar T = 0.65;
    const scalar dt = T/10;
    const label n = 200000;
    const label nRecords = 4;
    const scalar sdFactor = 1.4/std::sqrt(scalar(nRecords));

    scalar mean = 0;
    scalar rms = 0;
    scalar Testimated = 0;
    scalar rhoT = 0;
    scalar rho10T = 0;
    for (label seed = 0; seed < nRecords; ++seed)
    {
        wallShearFluctuation model
        (
            coupling("timeScale 0.65; seed " + std::to_string(seed) + ";"),
            nu
        );
        EXPECT_DOUBLE_EQ(model.timeScale(), T);
        EXPECT_DOUBLE_EQ(model.relativeRms(), 0.4);

        const scalarList r(record(model, n, dt));
        scalar m = 0;
        scalar sqrSum = 0;
        for (const scalar x : r)
        {
            m += x;
            sqrSum += x*x;
        }
        m /= n;
        mean += m/nRecords;
        rms += std::sqrt(sqrSum/n - m*m)/nRecords;
        // the integral time scale from the lag-one correlation
        Testimated += -dt/std::log(autocorrelation(r, 1))/nRecords;
        rhoT += autocorrelation(r, 10)/nRecords;
        rho10T += autocorrelation(r, 100)/nRecords;
    }

    Info<< "wallShearFluctuation, " << nRecords << " records: mean " << mean
        << ", rms " << rms << " (0.4), T from the lag-one correlation "
        << Testimated << " s (" << T << "), correlation at lag T " << rhoT
        << " (" << std::exp(-1.0) << "), at lag 10 T " << rho10T << " (0)"
        << endl;

    EXPECT_NEAR(mean, 0, 4*sdFactor*0.004);
    EXPECT_NEAR(rms, 0.4, 4*sdFactor*0.005*0.4);
    EXPECT_NEAR(Testimated/T, 1, 4*sdFactor*0.01);
    // the correlation one time scale apart: exp(-1)
    EXPECT_NEAR(rhoT, std::exp(-1.0), 4*sdFactor*0.0055);
    // far apart (10 T): uncorrelated, exp(-10) = 4.5e-5
    EXPECT_NEAR(rho10T, 0, 4*sdFactor*0.007);
}


// The time scale from wall units: T = T+ nu/u_tau^2
TEST(wallShearFluctuation, timeScaleFromWallUnits)
{
    // u_tau = 0.0124 m/s (tau = 0.154 Pa, CC0 at 0.20 m/s): T+ 100 ->
    // 100 x 1e-6/0.0124^2 = 0.6504 s
    wallShearFluctuation a(coupling("frictionVelocity 0.0124;"), nu);
    EXPECT_NEAR(a.timeScale(), 100*1e-6/(0.0124*0.0124), 1e-12);

    wallShearFluctuation b
    (
        coupling("frictionVelocity 0.0124; timeScalePlus 20;"),
        nu
    );
    EXPECT_NEAR(b.timeScale(), 20*1e-6/(0.0124*0.0124), 1e-12);
}


// The factor is max(0, 1 + r): never negative. With sigma 0.4 the
// Gaussian r is below -1 with probability Phi(-2.5) = 0.62 %; the record's
// fraction is known to about +-30 % (the clipped steps come in runs of a
// fraction of T, some 1,000 runs in 20,000 T), so 0.3-1.0 %
TEST(wallShearFluctuation, factorIsClippedAtZero)
{
    wallShearFluctuation model(coupling("timeScale 1; seed 3;"), nu);
    label nClipped = 0;
    const label n = 200000;
    for (label i = 0; i < n; ++i)
    {
        const scalar r = model.fluctuation(i, 0.1);
        const scalar f = model.factor(i, 0.1);
        ASSERT_GE(f, 0);
        if (r < -1)
        {
            ++nClipped;
            EXPECT_EQ(f, 0);
        }
        else
        {
            EXPECT_DOUBLE_EQ(f, 1 + r);
        }
    }
    const scalar fraction = scalar(nClipped)/n;
    EXPECT_GT(fraction, 0.003);
    EXPECT_LT(fraction, 0.010);
}


// Seeded: the same seed gives the same sequence, another seed another one
TEST(wallShearFluctuation, seededAndReproducible)
{
    wallShearFluctuation a(coupling("timeScale 0.5; seed 7;"), nu);
    wallShearFluctuation b(coupling("timeScale 0.5; seed 7;"), nu);
    wallShearFluctuation c(coupling("timeScale 0.5; seed 8;"), nu);
    label nDiffer = 0;
    for (label i = 0; i < 1000; ++i)
    {
        const scalar ra = a.fluctuation(i, 5e-4);
        EXPECT_EQ(ra, b.fluctuation(i, 5e-4));
        nDiffer += (ra != c.fluctuation(i, 5e-4));
    }
    EXPECT_EQ(nDiffer, 1000);
}


// Restart: the value of time index N computed directly (a restarted run's
// first call) is that of the run that went there step by step, bit for
// bit; going back to an earlier index gives that index's value again
TEST(wallShearFluctuation, restartReplaysTheSequence)
{
    const scalar dt = 5e-4;
    const label N = 4040;       // 2.02 s of the EFA case
    wallShearFluctuation run(coupling("frictionVelocity 0.0124;"), nu);
    scalarList values(N + 1);
    for (label i = 0; i <= N; ++i)
    {
        values[i] = run.fluctuation(i, dt);
    }

    wallShearFluctuation restarted(coupling("frictionVelocity 0.0124;"), nu);
    restarted.restart(N*dt, N);
    EXPECT_EQ(restarted.fluctuation(N, dt), values[N]);
    EXPECT_EQ(restarted.fluctuation(N/2, dt), values[N/2]);
    EXPECT_EQ(run.fluctuation(10, dt), values[10]);
}


// Restart from the written state (uniformState, what a restarted
// run reads from <time>/uniform/nearBedForcing): after the 100,040 steps
// of a capped sweep run (50.02 s of 0.5 ms) the state is written at 17
// digits and read into a new model, which continues with the values of the
// uninterrupted run, bit for bit, having drawn nothing to get there (the
// replay from the seed draws every one of the 100,040 steps); a state of
// another seed is refused (the replay then gives that seed's sequence).
TEST(wallShearFluctuation, restartFromTheWrittenState)
{
    const scalar dt = 5e-4;
    const label N = 100040;
    const label M = 1000;
    const string coeffs("frictionVelocity 0.0124; seed 3;");

    wallShearFluctuation run(coupling(coeffs), nu);
    for (label i = 0; i <= N; ++i)
    {
        run.fluctuation(i, dt);
    }
    OStringStream os;
    os.precision(17);
    run.writeState(os);
    IStringStream is(os.str());
    const dictionary state(is);

    scalarList values(M + 1);
    forAll(values, k)
    {
        values[k] = run.fluctuation(N + k, dt);
    }

    wallShearFluctuation restarted(coupling(coeffs), nu);
    ASSERT_TRUE(restarted.readState(state));
    EXPECT_EQ(restarted.fluctuation(N, dt), values[0]);
    EXPECT_EQ(restarted.nDrawn(), 0);
    label nDiffer = 0;
    for (label k = 1; k <= M; ++k)
    {
        nDiffer += (restarted.fluctuation(N + k, dt) != values[k]);
    }
    EXPECT_EQ(nDiffer, 0);
    EXPECT_EQ(restarted.nDrawn(), M);

    // Without the state: the same value, by the replay of every step
    wallShearFluctuation replayed(coupling(coeffs), nu);
    EXPECT_EQ(replayed.fluctuation(N, dt), values[0]);
    EXPECT_EQ(replayed.nDrawn(), N);

    // Another seed's state is not used
    wallShearFluctuation other(coupling("frictionVelocity 0.0124; seed 4;"), nu);
    EXPECT_FALSE(other.readState(state));
    EXPECT_NE(other.fluctuation(N, dt), values[0]);
}


TEST(wallShearFluctuation, exposedRegion)
{
    wallShearFluctuation model(coupling("timeScale 1;"), nu);
    EXPECT_TRUE(model.exposed(point(1.3, 0.025, 0.0005)));
    // below the bed plane z = 0 (inside the tube) and upstream
    EXPECT_FALSE(model.exposed(point(1.3, 0.025, -0.0005)));
    EXPECT_FALSE(model.exposed(point(1.2, 0.025, 0.0005)));
}


TEST(nearBedForcingModel, selectionAndBadInput)
{
    // the default: none, which changes nothing
    autoPtr<nearBedForcingModel> none(select(""));
    EXPECT_FALSE(none->active());
    EXPECT_EQ(none->type(), word("none"));
    EXPECT_EQ(none->factor(10, 5e-4), 1);
    EXPECT_FALSE(none->exposed(point(1.3, 0.025, 0.0005)));

    EXPECT_TRUE
    (
        select
        (
            "nearBedForcing wallShearFluctuation;"
            "wallShearFluctuationCoeffs { bounds (0 0 0) (1 1 1);"
            " timeScale 1; }"
        )->active()
    );

    // unknown model, missing coefficients, out of range, empty box
    EXPECT_THROW(select("nearBedForcing wallShear;"), Foam::error);
    EXPECT_THROW
    (
        select("nearBedForcing wallShearFluctuation;"),
        Foam::error
    );
    EXPECT_THROW
    (
        wallShearFluctuation(coupling(""), nu),
        Foam::error
    );
    EXPECT_THROW
    (
        wallShearFluctuation(coupling("timeScale 1; relativeRms -0.4;"), nu),
        Foam::error
    );
    EXPECT_THROW
    (
        wallShearFluctuation(coupling("frictionVelocity 0;"), nu),
        Foam::error
    );
    IStringStream is
    (
        "wallShearFluctuationCoeffs { bounds (1 1 1) (0 0 0); timeScale 1; }"
    );
    EXPECT_THROW(wallShearFluctuation(dictionary(is), nu), Foam::error);
}


// ************************************************************************* //
