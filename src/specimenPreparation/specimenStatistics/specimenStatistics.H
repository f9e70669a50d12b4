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
    Foam::specimenStatistics

Group
    grpSpecimenPreparation

Description
    The measured state of a specimen in its tube (statistics stage of
    specimenPreparation). Axial coordinates s are relative to the tube top
    (the point 'centre' on the axis), positive outwards:
    - the top surface: over square columns of width w = 2r/n_c,
      n_c = floor(2r/D50) + 1, whose centre is inside r - D50/2, the
      highest grain top of the column; its mean, minimum and maximum, and
      the range of the means over zones of 3 x 3 columns (zones of at least
      4 columns);
    - the void ratio of the whole specimen, the cylinder between the piston
      s_p and the mean top surface s_t:
      \f[
          e = \frac{\pi r^2 (s_t - s_p)}{\sum_i \pi d_i^3/6} - 1
      \f]
    - the void ratio of the interior (points farther than D50 from the
      tube wall, the piston and the mean top surface), a Monte-Carlo
      estimate with nSamples points (fixed seed 4321);
    - the coordination numbers (demCloud::coordinationNumber, with and
      without walls; the interior grains, counting the listed pairs that
      overlap);
    - the grains below the piston or outside the tube by more than the
      overlap tolerance times their diameter, and the maximum speed.

SourceFiles
    specimenStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef specimenStatistics_H
#define specimenStatistics_H

#include "demCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class specimenStatistics Declaration
\*---------------------------------------------------------------------------*/

class specimenStatistics
{
public:

    // Public Data

        label n = 0;
        scalar zPiston = 0;
        scalar topMean = 0;
        scalar topMin = 0;
        scalar topMax = 0;
        label nColumns = 0;
        scalar zoneMin = 0;
        scalar zoneMax = 0;
        scalar voidRatio = 0;
        scalar interiorVoidRatio = 0;
        scalar interiorHeight = 0;
        scalar coordination = 0;
        scalar coordinationWalls = 0;
        scalar interiorCoordination = 0;
        label nInterior = 0;
        label nBelowPiston = 0;
        label nOutside = 0;
        scalar maxSpeed = 0;


    // Static Member Functions

        //- Unit vectors e1, e2 normal to the unit vector axis (e1 along
        //  axis x (1 0 0), or axis x (0 1 0) if axis is near x)
        static void lateralFrame(const vector& axis, vector& e1, vector& e2);


    // Constructors

        //- Construct empty (all zero)
        specimenStatistics() = default;

        //- Measure the cloud in the tube (centre on the axis at the tube
        //  top, unit axis, radius) with its piston wall pistoni
        specimenStatistics
        (
            const demCloud& cloud,
            const vector& centre,
            const vector& axis,
            const scalar radius,
            const scalar d50,
            const label pistoni,
            const label nSamples,
            const scalar overlapTol
        );


    // Member Functions

        //- Log the statistics of a stage
        void report(const word& stage) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
