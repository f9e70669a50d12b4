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

Class
    Foam::bondStrengthDistribution

Group
    grpMicpCohesion

Description
    The relative strength s (mean 1) of the cemented bond of one contact,
    drawn reproducibly: the draw depends only on the seed and on the pair
    of particle ids (not on the order contacts are visited, nor on the
    domain decomposition). The paper (Sec. 5.1, 5.2) explains its
    overestimated erosion rates by a uniform bond strength; Ham et al.
    (2022) report a wide distribution of cementation among contacts.

    - uniform: s uniform on [1 - sqrt(3) CoV, 1 + sqrt(3) CoV]
      (mean 1, standard deviation CoV; CoV <= 1/sqrt(3) keeps s >= 0;
      CoV = 0 gives the paper's uniform bonds);
    - lognormal: ln s normal with
      \f$ \sigma^2 = \ln(1 + CoV^2),\ \mu = -\sigma^2/2 \f$
      (mean 1, coefficient of variation CoV);
    - table: s takes the listed values with the listed (relative)
      probabilities, e.g. a histogram of contact cementation.

Usage
    \verbatim
    distribution            lognormal;  // uniform | lognormal | table
    coefficientOfVariation  0.5;
    seed                    1234;
    table                   ((0.2 0.3) (1 0.4) (1.9 0.3)); // (s weight)
    \endverbatim

    \table
        Property               | Description              | Required | Default
        distribution           | uniform, lognormal, table | yes |
        coefficientOfVariation | CoV >= 0 (uniform, lognormal) | no | 0
        seed                   | integer seed             | no  | 0
        table                  | (s weight) pairs (table) | table only |
    \endtable

SourceFiles
    bondStrengthDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef bondStrengthDistribution_H
#define bondStrengthDistribution_H

#include "dictionary.H"
#include "MinMax.H"
#include "Enum.H"
#include "List.H"
#include "Tuple2.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                  Class bondStrengthDistribution Declaration
\*---------------------------------------------------------------------------*/

class bondStrengthDistribution
{
public:

    // Public Data Types

        //- The distributions
        enum class distributionType
        {
            uniform,
            lognormal,
            table
        };

        //- Their names
        static const Enum<distributionType> distributionTypeNames;


private:

    // Private Data

        //- Distribution
        distributionType type_;

        //- Coefficient of variation
        scalar coefficientOfVariation_;

        //- Seed
        label seed_;

        //- Table values s
        scalarList values_;

        //- Cumulative probabilities of the table values, last = 1
        scalarList cumulative_;


    // Private Member Functions

        //- A seed for the pair (idI, idJ), symmetric in the ids
        label pairSeed(const label idI, const label idJ) const;


public:

    // Constructors

        //- Construct from dictionary
        explicit bondStrengthDistribution(const dictionary& dict);


    // Member Functions

        //- Distribution
        distributionType type() const
        {
            return type_;
        }

        //- Relative strength of the bond between particles idI and idJ
        scalar sample(const label idI, const label idJ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
