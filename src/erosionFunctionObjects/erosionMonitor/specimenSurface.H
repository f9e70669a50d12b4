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
    Foam::specimenSurface

Group
    grpErosionFunctionObjects

Description
    The geometry of the EFA specimen for the erosion monitor: a disc of
    radius R centred at c (the top of the tube, level with the channel
    bottom), with the vertical unit vector e_z (out of the specimen, into
    the flow) and the flow direction e_f (made normal to e_z). For a grain
    at x:
    \f[
        h = (\vec x - \vec c)\cdot\vec e_z, \quad
        s = (\vec x - \vec c)\cdot\vec e_f, \quad
        r = |(\vec x - \vec c) - h\,\vec e_z|
    \f]

    Windows (the paper's ultrasonic channels Ch1-Ch3 for N = 3): N strips
    of equal width 2R/N across the disc along the flow, window i covering
    -R + 2R i/N <= s < -R + 2R (i+1)/N; window 0 is the front (upstream).
    A grain belongs to the window of its centre if r <= R.

    Specimen region: r <= R and -depth <= h <= regionTop (grain centres).
    A grain above regionTop is carried by the flow (a grain resting on the
    1 mm protrusion has its centre below 1 mm + d/2), one below -depth has
    left through the bottom of the tube.

    Surface height of a window: the mean of the tops h + d/2 of the k
    highest grains of the window in the region (all of them if fewer than
    k). A single grain lifted above the surface changes it by at most
    (its lift)/k, and with k well below the number of grains of the top
    layer the height is that of the top layer. An empty window has lost
    all its grains: its height is the bottom of the specimen, -depth.

    \vartable
        \vec c  | centre of the specimen top [m]
        R       | specimen radius [m]
        N       | number of windows [-]
        k       | number of highest grains averaged [-]
    \endvartable

SourceFiles
    specimenSurface.C

\*---------------------------------------------------------------------------*/

#ifndef specimenSurface_H
#define specimenSurface_H

#include "point.H"
#include "scalarList.H"
#include "labelList.H"
#include "UList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class dictionary;

/*---------------------------------------------------------------------------*\
                       Class specimenSurface Declaration
\*---------------------------------------------------------------------------*/

class specimenSurface
{
    // Private Data

        //- Centre of the specimen top [m]
        point centre_;

        //- Radius [m]
        scalar radius_;

        //- Unit flow direction (normal to vertical_)
        vector flow_;

        //- Unit vertical direction
        vector vertical_;

        //- Number of windows along the flow
        label nWindows_;

        //- Depth of the specimen below the centre plane [m]
        scalar depth_;

        //- Highest grain centre of the specimen region [m]
        scalar regionTop_;

        //- Number of highest grains averaged
        label nTopGrains_;


public:

    // Static Data

        //- Defaults: the EFA tutorial (tube at x = 1.3 m, y = 0.025 m, top
        //  at z = 0, 10 mm diameter, flow along +x)
        static const point centreDefault;
        static constexpr scalar radiusDefault = 5e-3;
        static constexpr label nWindowsDefault = 3;
        static constexpr scalar depthDefault = 1e-2;
        static constexpr scalar regionTopDefault = 2e-3;
        static constexpr label nTopGrainsDefault = 5;


    // Constructors

        //- Construct from components (directions need not be unit)
        specimenSurface
        (
            const point& centre,
            const scalar radius,
            const vector& flowDirection,
            const vector& verticalDirection,
            const label nWindows = nWindowsDefault,
            const scalar depth = depthDefault,
            const scalar regionTop = regionTopDefault,
            const label nTopGrains = nTopGrainsDefault
        );

        //- Construct from dictionary entries centre, radius, flowDirection,
        //  verticalDirection, nWindows, depth, regionTop, nTopGrains (all
        //  optional, FatalIOError on invalid values)
        explicit specimenSurface(const dictionary& dict);


    // Member Functions

        // Access

            const point& centre() const { return centre_; }
            scalar radius() const { return radius_; }
            const vector& flowDirection() const { return flow_; }
            const vector& verticalDirection() const { return vertical_; }
            label nWindows() const { return nWindows_; }
            scalar depth() const { return depth_; }
            scalar regionTop() const { return regionTop_; }
            label nTopGrains() const { return nTopGrains_; }


        // Geometry

            //- Height h of x above the centre plane [m]
            scalar height(const point& x) const;

            //- Window of x (0 = front), -1 outside the disc (r > R)
            label window(const point& x) const;

            //- Is the grain centre x in the specimen region?
            bool inRegion(const point& x) const;


        // Surface

            //- Mean of the k largest values (all if fewer); 0 if empty
            static scalar meanOfHighest(scalarList values, const label k);

            //- Surface height of every window [m] from grain centres and
            //  diameters
            scalarList surfaceHeights
            (
                const UList<point>& positions,
                const UList<scalar>& diameters
            ) const;

            //- Number of grains of each window in the region
            labelList windowCounts(const UList<point>& positions) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
