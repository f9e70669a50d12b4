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
    The Gosman-Ioannides eddy-interaction model: the fluctuations have the
    statistics of isotropic turbulence of energy k (zero mean, variance
    2k/3 per component, uncorrelated components), a grain keeps an eddy
    for its lifetime or for the time it takes to travel l_e relative to it
    (integrated here step by step from the grain's equation of motion),
    the sequence of a grain does not depend on the other grains, removed
    grains are forgotten, and the selector names a wrong model.

\*---------------------------------------------------------------------------*/

#include "gosmanIoannides.H"
#include "noTurbulentDispersion.H"
#include "IStringStream.H"
#include "tensor.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// Near-bed turbulence of the EFA channel at 0.20 m/s (u_tau 0.012 m/s,
// k = u_tau^2/sqrt(C_mu) of a wall function, epsilon from omega ~ 50 1/s):
// the order of magnitude the model meets in the tutorials
const scalar k = 5e-4;          // [m2/s2]
const scalar epsilon = 2.25e-3; // [m2/s3]

autoPtr<turbulentDispersionModel> select(const string& entries)
{
    IStringStream is(entries);
    const dictionary dict(is);
    return turbulentDispersionModel::New(dict);
}

}


TEST(gosmanIoannides, statisticsOfIsotropicTurbulence)
{
    gosmanIoannides model(dictionary::null);

    // First eddies of many grains: independent samples of u'
    const label n = 40000;
    vector mean(Zero);
    tensor second(Zero);
    for (label id = 0; id < n; ++id)
    {
        const vector u =
            model.fluctuation(id, {k, epsilon, 0.05, 0.02}, 1e-4);
        mean += u/n;
        second += (u*u)/n;
    }

    const scalar variance = 2*k/3;
    const scalar sigma = std::sqrt(variance);

    // Sampling errors of n samples: mean sigma/sqrt(n), variance
    // sigma^2 sqrt(2/n), covariance sigma^2/sqrt(n); allow 4 of them
    // (a chance of about 1e-4 per check of failing by bad luck; the seed
    // is fixed, so the result is the same every run)
    for (direction c = 0; c < 3; ++c)
    {
        EXPECT_NEAR(mean[c], 0, 4*sigma/std::sqrt(scalar(n)));
    }
    EXPECT_NEAR(second.xx(), variance, 4*variance*std::sqrt(2.0/n));
    EXPECT_NEAR(second.yy(), variance, 4*variance*std::sqrt(2.0/n));
    EXPECT_NEAR(second.zz(), variance, 4*variance*std::sqrt(2.0/n));
    EXPECT_NEAR(second.xy(), 0, 4*variance/std::sqrt(scalar(n)));
    EXPECT_NEAR(second.xz(), 0, 4*variance/std::sqrt(scalar(n)));
    EXPECT_NEAR(second.yz(), 0, 4*variance/std::sqrt(scalar(n)));

    // k is half the mean square of the fluctuation
    EXPECT_NEAR(0.5*tr(second), k, 4*k*std::sqrt(2.0/(3*n)));
}


TEST(gosmanIoannides, fourthMomentIsGaussian)
{
    // A normal variate has <u^4> = 3 sigma^4 (a uniform or a fixed
    // magnitude would give 1.8 or 1)
    gosmanIoannides model(dictionary::null);
    const label n = 40000;
    scalar fourth = 0;
    for (label id = 0; id < n; ++id)
    {
        const scalar ux =
            model.fluctuation(id, {k, epsilon, 0.05, 0.02}, 1e-4).x();
        fourth += pow4(ux)/n;
    }
    const scalar sigma4 = sqr(2*k/3);
    // standard deviation of the sample mean of u^4: sqrt(96/n) sigma^4
    EXPECT_NEAR(fourth/sigma4, 3, 4*std::sqrt(96.0/n));
}


TEST(gosmanIoannides, eddyHeldForItsLifetime)
{
    // A grain that moves with the mean fluid (relative speed 0) stays in
    // each eddy for the eddy's lifetime l_e/sigma (Gosman & Ioannides
    // 1983): count the draws over 100 lifetimes
    gosmanIoannides model(dictionary::null);
    const scalar le = std::pow(0.09, 0.75)*std::pow(k, 1.5)/epsilon;
    const scalar lifetime = le/std::sqrt(2*k/3);
    const scalar dt = lifetime/37.5;    // not a divisor: the draws round up

    vector last(Zero);
    label changes = 0;
    const label steps = 100*37.5;
    for (label step = 0; step < steps; ++step)
    {
        const vector u = model.fluctuation(7, {k, epsilon, 0, 0.02}, dt);
        if (u != last)
        {
            ++changes;
            last = u;
        }
    }
    // each eddy lasts ceil(37.5) = 38 steps: 3750/38 = 98.7 eddies
    EXPECT_EQ(changes, label(std::ceil(steps/38.0)));
    EXPECT_EQ(model.currentEddy(7).count, changes);
}


TEST(gosmanIoannides, crossingTimeFromTheGrainsMotion)
{
    // A grain entering an eddy at relative speed w slows relative to it as
    // dw/dt = -w/tau_p; it leaves when it has travelled l_e. Integrate
    // that (explicit steps of tau_p/1e5) and compare with the model's
    // interaction time, for travel distances tau_p w of 1.2 to 10 l_e
    gosmanIoannides model(dictionary::null);
    const scalar le = model.eddyLength(k, epsilon);
    const scalar lifetime = le/std::sqrt(2*k/3);

    for (const scalar ratio : {1.2, 2.0, 10.0})
    {
        const scalar tauP = 0.01;
        const scalar w0 = ratio*le/tauP;

        const scalar h = tauP*1e-5;
        scalar w = w0;
        scalar s = 0;
        scalar t = 0;
        while (s < le)
        {
            // exact per step for the linear equation, so only the
            // crossing's rounding to a step (1e-5 tau_p) is an error
            const scalar wNext = w*std::exp(-h/tauP);
            s += tauP*(w - wNext);
            w = wNext;
            t += h;
        }

        const scalar expected = std::min(t, lifetime);
        EXPECT_NEAR
        (
            model.interactionTime({k, epsilon, w0, tauP}),
            expected,
            2*h
        ) << "travel " << ratio << " l_e";
    }

    // A grain that cannot travel l_e stays for the eddy's lifetime
    EXPECT_DOUBLE_EQ
    (
        model.interactionTime({k, epsilon, 0.5*le/0.01, 0.01}),
        lifetime
    );
}


TEST(gosmanIoannides, independentOfOrderAndOtherGrains)
{
    // Grains evaluated in another order, with other grains in between, by
    // another instance: the same eddies
    gosmanIoannides forward(dictionary::null);
    gosmanIoannides backward(dictionary::null);
    List<vector> a(50), b(50);
    for (label id = 0; id < 50; ++id)
    {
        a[id] = forward.fluctuation(id, {k, epsilon, 0.05, 0.02}, 1e-4);
    }
    for (label id = 149; id >= 0; --id)
    {
        const vector u =
            backward.fluctuation(id, {k, epsilon, 0.05, 0.02}, 1e-4);
        if (id < 50)
        {
            b[id] = u;
        }
    }
    for (label id = 0; id < 50; ++id)
    {
        EXPECT_EQ(a[id], b[id]) << "grain " << id;
    }

    // ... and another seed gives other eddies
    IStringStream is("gosmanIoannidesCoeffs { seed 3; }");
    gosmanIoannides reseeded((dictionary(is)));
    EXPECT_NE(reseeded.fluctuation(0, {k, epsilon, 0.05, 0.02}, 1e-4), a[0]);
}


TEST(gosmanIoannides, noTurbulenceNoFluctuation)
{
    gosmanIoannides model(dictionary::null);
    EXPECT_EQ(model.fluctuation(1, {0, 0, 0.05, 0.02}, 1e-4), vector::zero);
    // and the grain draws again as soon as there is turbulence
    EXPECT_NE(model.fluctuation(1, {k, epsilon, 0.05, 0.02}, 1e-4), vector::zero);
}


TEST(gosmanIoannides, synchroniseForgetsRemovedGrains)
{
    gosmanIoannides model(dictionary::null);
    const vector u0 = model.fluctuation(0, {k, epsilon, 0, 0.02}, 1e-4);
    model.fluctuation(1, {k, epsilon, 0, 0.02}, 1e-4);

    // grain 1 has left the cloud
    model.synchronise(labelList({0}), labelList({0}));
    EXPECT_EQ(model.currentEddy(1).count, 0);
    EXPECT_EQ(model.currentEddy(0).count, 1);
    EXPECT_EQ(model.currentEddy(0).velocity, u0);
}


TEST(turbulentDispersionModel, selection)
{
    EXPECT_FALSE(select("")->active());
    EXPECT_EQ(select("")->type(), word("none"));
    EXPECT_TRUE(select("turbulentDispersion gosmanIoannides;")->active());
    EXPECT_THROW(select("turbulentDispersion gosman;"), Foam::error);
    EXPECT_THROW
    (
        select
        (
            "turbulentDispersion gosmanIoannides;"
            "gosmanIoannidesCoeffs { Cmu -1; }"
        ),
        Foam::error
    );
}


// ************************************************************************* //
