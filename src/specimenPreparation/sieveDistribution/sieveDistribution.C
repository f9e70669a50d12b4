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

\*---------------------------------------------------------------------------*/

#include "sieveDistribution.H"
#include "mathematicalConstants.H"

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::label Foam::sieveDistribution::nBins = 400;

const Foam::label Foam::sieveDistribution::nQuadrature = 20000;


Foam::List<Foam::Tuple2<Foam::scalar, Foam::scalar>>
Foam::sieveDistribution::ottawa2030()
{
    return List<Tuple2<scalar, scalar>>
    ({
        {0.60e-3, 0}, {0.71e-3, 0.25}, {0.77e-3, 0.5}, {0.85e-3, 1}
    });
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sieveDistribution::check(const dictionary& dict) const
{
    if (sieve_.size() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'sieve': at least two (diameter passing) rows needed"
            << exit(FatalIOError);
    }
    for (label k = 1; k < sieve_.size(); ++k)
    {
        if
        (
            sieve_[k].first() <= sieve_[k-1].first()
         || sieve_[k].second() < sieve_[k-1].second()
        )
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'sieve': diameters must increase and the passing "
                << "fractions must not decrease (row " << k << ")"
                << exit(FatalIOError);
        }
    }
}


void Foam::sieveDistribution::tabulate()
{
    // Fine discretisation: number density ~ mass density / d^3
    const scalar d0 = sieve_.first().first();
    const scalar d1 = sieve_.last().first();
    d_.setSize(nBins + 1);
    cdf_.setSize(nBins + 1);
    cdf_[0] = 0;
    auto massPassing = [&](const scalar x)
    {
        for (label k = 1; k < sieve_.size(); ++k)
        {
            if (x <= sieve_[k].first())
            {
                const scalar t =
                    (x - sieve_[k-1].first())
                   /(sieve_[k].first() - sieve_[k-1].first());
                return sieve_[k-1].second()
                  + t*(sieve_[k].second() - sieve_[k-1].second());
            }
        }
        return sieve_.last().second();
    };
    for (label b = 0; b <= nBins; ++b)
    {
        d_[b] = d0 + (d1 - d0)*b/nBins;
    }
    for (label b = 1; b <= nBins; ++b)
    {
        const scalar dm = 0.5*(d_[b] + d_[b-1]);
        const scalar dMass = massPassing(d_[b]) - massPassing(d_[b-1]);
        cdf_[b] = cdf_[b-1] + dMass/pow3(dm);
    }
    const scalar total = cdf_.last();
    for (scalar& c : cdf_)
    {
        c /= total;
    }
}


void Foam::sieveDistribution::moments()
{
    // Mean grain volume of the number distribution (quadrature)
    const label nq = nQuadrature;
    meanVolume_ = 0;
    for (label k = 0; k < nq; ++k)
    {
        meanVolume_ += pi*pow3(sample((k + 0.5)/nq))/6;
    }
    meanVolume_ /= nq;

    // Mass median
    d50_ = 0;
    scalar m = 0, mTot = 0;
    scalarList dq(nq);
    for (label k = 0; k < nq; ++k)
    {
        dq[k] = sample((k + 0.5)/nq);
        mTot += pow3(dq[k]);
    }
    for (label k = 0; k < nq && m < 0.5*mTot; ++k)
    {
        m += pow3(dq[k]);
        d50_ = dq[k];
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sieveDistribution::sieveDistribution
(
    const List<Tuple2<scalar, scalar>>& sieve,
    const dictionary& dict
)
:
    sieve_(sieve),
    meanVolume_(0),
    d50_(0)
{
    check(dict);
    tabulate();
    moments();
}


Foam::sieveDistribution::sieveDistribution(const dictionary& dict)
:
    sieveDistribution
    (
        dict.getOrDefault<List<Tuple2<scalar, scalar>>>
        (
            "sieve",
            ottawa2030()
        ),
        dict
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sieveDistribution::sample(const scalar u) const
{
    label b = 1;
    while (b < cdf_.size() - 1 && cdf_[b] < u) ++b;
    const scalar t = (u - cdf_[b-1])/max(cdf_[b] - cdf_[b-1], VSMALL);
    return d_[b-1] + t*(d_[b] - d_[b-1]);
}


// ************************************************************************* //
