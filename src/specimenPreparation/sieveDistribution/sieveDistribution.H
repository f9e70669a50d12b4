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
    Foam::sieveDistribution

Group
    grpSpecimenPreparation

Description
    Grain-size distribution of a mass-based sieve table (diameter [m], mass
    fraction passing), as the number distribution the generation samples.

    The mass passing P(d) is linear between the rows. The number density is
    the mass density over d^3, tabulated on 400 equal bins between the
    first and last diameter (midpoint rule):
    \f[
        F_n(d_b) = \frac{\sum_{k \le b} \Delta P_k / d_{m,k}^3}
                        {\sum_{k} \Delta P_k / d_{m,k}^3}
    \f]
    sample(u) inverts F_n linearly within a bin. meanVolume() is the mean
    grain volume of the number distribution (midpoint quadrature of the
    quantile function, 20000 points) and d50() the mass median of the same
    points.

    The table is checked: at least two rows, diameters increasing, passing
    fractions not decreasing (FatalIOError naming the entry 'sieve').

Usage
    \verbatim
    sieve ((0.60e-3 0) (0.71e-3 0.25) (0.77e-3 0.5) (0.85e-3 1));
    \endverbatim

SourceFiles
    sieveDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef sieveDistribution_H
#define sieveDistribution_H

#include "scalarList.H"
#include "Tuple2.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class sieveDistribution Declaration
\*---------------------------------------------------------------------------*/

class sieveDistribution
{
    // Private Data

        //- The sieve table (diameter [m], mass fraction passing)
        List<Tuple2<scalar, scalar>> sieve_;

        //- Tabulated diameters [m]
        scalarList d_;

        //- Number CDF at d_
        scalarList cdf_;

        //- Mean grain volume of the number distribution [m^3]
        scalar meanVolume_;

        //- Mass median diameter [m]
        scalar d50_;


    // Private Member Functions

        //- Check the table; FatalIOError in dict naming 'sieve'
        void check(const dictionary& dict) const;

        //- Tabulate the number CDF
        void tabulate();

        //- Mean volume and mass median by quadrature
        void moments();


public:

    // Static Data

        //- Number of bins of the CDF table
        static const label nBins;

        //- Number of quadrature points of meanVolume() and d50()
        static const label nQuadrature;

        //- The default table: Ottawa 20/30 (0.60-0.85 mm, D50 0.77 mm)
        static List<Tuple2<scalar, scalar>> ottawa2030();


    // Constructors

        //- Construct from a table; dict is where errors are reported
        sieveDistribution
        (
            const List<Tuple2<scalar, scalar>>& sieve,
            const dictionary& dict
        );

        //- Construct from the entry 'sieve' of dict (default ottawa2030)
        explicit sieveDistribution(const dictionary& dict);


    // Member Functions

        //- The table
        const List<Tuple2<scalar, scalar>>& table() const { return sieve_; }

        //- Smallest and largest diameter [m]
        scalar dMin() const { return sieve_.first().first(); }
        scalar dMax() const { return sieve_.last().first(); }

        //- Diameter at the number-CDF value u in [0, 1]
        scalar sample(const scalar u) const;

        //- Mean grain volume of the number distribution [m^3]
        scalar meanVolume() const { return meanVolume_; }

        //- Mass median diameter [m]
        scalar d50() const { return d50_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
