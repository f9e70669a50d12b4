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

#include "bondStrengthDistribution.H"
#include "Random.H"

#include <cstdint>

// * * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::bondStrengthDistribution::distributionType>
Foam::bondStrengthDistribution::distributionTypeNames
({
    { distributionType::uniform, "uniform" },
    { distributionType::lognormal, "lognormal" },
    { distributionType::table, "table" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::bondStrengthDistribution::pairSeed
(
    const label idI,
    const label idJ
) const
{
    // splitmix64 finaliser (Steele, Lea & Flood 2014) of (seed, min, max):
    // decorrelates neighbouring ids before they seed the 48-bit LCG
    std::uint64_t z =
        static_cast<std::uint64_t>(static_cast<std::uint32_t>(seed_))
      ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(min(idI, idJ)))
         << 32)
      ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(max(idI, idJ)))
         *0x9E3779B97F4A7C15ULL);

    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27))*0x94D049BB133111EBULL;
    z ^= (z >> 31);

    return static_cast<label>(z & 0x7FFFFFFFULL);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bondStrengthDistribution::bondStrengthDistribution
(
    const dictionary& dict
)
:
    type_(distributionTypeNames.get("distribution", dict)),
    coefficientOfVariation_
    (
        dict.getCheckOrDefault<scalar>
        (
            "coefficientOfVariation", 0, scalarMinMax::ge(0)
        )
    ),
    seed_(dict.getOrDefault<label>("seed", 0)),
    values_(),
    cumulative_()
{
    if
    (
        type_ == distributionType::uniform
     && coefficientOfVariation_ > 1/std::sqrt(3.0)
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'coefficientOfVariation' " << coefficientOfVariation_
            << " above 1/sqrt(3): a uniform distribution of mean 1 would"
            << " give negative strengths" << nl
            << exit(FatalIOError);
    }

    if (type_ == distributionType::table)
    {
        const List<Tuple2<scalar, scalar>> table
        (
            dict.get<List<Tuple2<scalar, scalar>>>("table")
        );

        values_.setSize(table.size());
        cumulative_.setSize(table.size());

        scalar sum = 0;
        forAll(table, i)
        {
            if (table[i].first() < 0 || table[i].second() < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'table': negative strength or weight "
                    << table[i] << nl
                    << exit(FatalIOError);
            }
            values_[i] = table[i].first();
            sum += table[i].second();
            cumulative_[i] = sum;
        }

        if (sum <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'table' has no positive weight" << nl
                << exit(FatalIOError);
        }

        for (scalar& cdf : cumulative_)
        {
            cdf /= sum;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bondStrengthDistribution::sample
(
    const label idI,
    const label idJ
) const
{
    Random rnd(pairSeed(idI, idJ));

    switch (type_)
    {
        case distributionType::uniform:
        {
            const scalar u = rnd.sample01<scalar>();
            return 1 + std::sqrt(3.0)*coefficientOfVariation_*(2*u - 1);
        }

        case distributionType::lognormal:
        {
            const scalar sigma2 = std::log(1 + sqr(coefficientOfVariation_));
            return std::exp
            (
                -0.5*sigma2 + std::sqrt(sigma2)*rnd.GaussNormal<scalar>()
            );
        }

        case distributionType::table:
        {
            const scalar u = rnd.sample01<scalar>();
            forAll(cumulative_, i)
            {
                if (u < cumulative_[i])
                {
                    return values_[i];
                }
            }
            return values_.last();
        }
    }

    return 1;
}


// ************************************************************************* //
