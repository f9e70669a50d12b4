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
    specimenSurface (the erosion monitor's geometry): window assignment at
    and around the window boundaries s = -R/3, R/3 of the EFA specimen
    (R = 5 mm), a rotated specimen, the specimen region, the mean of the k
    highest values, and the surface height of synthetic grain layouts whose
    answer follows from the layout (a square lattice of equal grains, a
    stray grain, an empty window, a grain carried above the region).

    Tolerances: 1e-12 m on heights of 1e-3 m (the estimator is a mean of a
    few numbers: round-off only).

\*---------------------------------------------------------------------------*/

#include "specimenSurface.H"
#include "dictionary.H"
#include "DynamicList.H"
#include "error.H"

#undef Log
#include <gtest/gtest.h>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar R = 5e-3;
const point c(1.3, 0.025, 0);

specimenSurface efa()
{
    return specimenSurface(c, R, vector(1, 0, 0), vector(0, 0, 1));
}

// Point at flow offset s, lateral offset y, height h from the centre
point at(const scalar s, const scalar y, const scalar h)
{
    return c + vector(s, y, h);
}

}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(specimenSurface, windowsAreEqualStripsAlongTheFlow)
{
    const specimenSurface s(efa());
    const scalar b = R/3;   // window boundaries at s = -R/3 and R/3

    EXPECT_EQ(s.window(at(-0.999*R, 0, 0)), 0);
    EXPECT_EQ(s.window(at(-b - 1e-6, 0, 0)), 0);
    EXPECT_EQ(s.window(at(-b + 1e-6, 0, 0)), 1);
    EXPECT_EQ(s.window(at(0, 0, 0)), 1);
    EXPECT_EQ(s.window(at(b - 1e-6, 0, 0)), 1);
    EXPECT_EQ(s.window(at(b + 1e-6, 0, 0)), 2);
    EXPECT_EQ(s.window(at(R, 0, 0)), 2);        // on the rim: last window
    EXPECT_EQ(s.window(at(-R, 0, 0)), 0);

    // The height does not change the window
    EXPECT_EQ(s.window(at(b + 1e-6, 0, -4e-3)), 2);
    EXPECT_EQ(s.window(at(-b - 1e-6, 0, 1e-3)), 0);

    // Lateral offset: inside the disc up to r = R
    EXPECT_EQ(s.window(at(0, 0.99*R, 0)), 1);
    EXPECT_EQ(s.window(at(0, 1.01*R, 0)), -1);
    EXPECT_EQ(s.window(at(0.8*R, 0.8*R, 0)), -1);   // r = 1.13 R
    EXPECT_EQ(s.window(at(0.6*R, 0.6*R, 0)), 2);    // r = 0.85 R
}


TEST(specimenSurface, fiveWindows)
{
    const specimenSurface s(c, R, vector(1, 0, 0), vector(0, 0, 1), 5);
    // Strips of 2 mm: [-5,-3) [-3,-1) [-1,1) [1,3) [3,5]
    EXPECT_EQ(s.window(at(-3.1e-3, 0, 0)), 0);
    EXPECT_EQ(s.window(at(-2.9e-3, 0, 0)), 1);
    EXPECT_EQ(s.window(at(0.9e-3, 0, 0)), 2);
    EXPECT_EQ(s.window(at(1.1e-3, 0, 0)), 3);
    EXPECT_EQ(s.window(at(4.9e-3, 0, 0)), 4);
}


TEST(specimenSurface, rotatedSpecimenAndObliqueFlowDirection)
{
    // Vertical along +x, flow along +y given with a vertical component
    // (removed): s = (x - c).e_y
    const point c2(0, 0, 0);
    const specimenSurface s(c2, R, vector(0.3, 1, 0), vector(2, 0, 0));

    EXPECT_NEAR(mag(s.flowDirection() - vector(0, 1, 0)), 0, 1e-15);
    EXPECT_NEAR(mag(s.verticalDirection() - vector(1, 0, 0)), 0, 1e-15);
    EXPECT_EQ(s.window(point(7e-4, -4e-3, 0)), 0);
    EXPECT_EQ(s.window(point(7e-4, 4e-3, 0)), 2);
    EXPECT_EQ(s.window(point(7e-4, 0, 4e-3)), 1);
    EXPECT_NEAR(s.height(point(7e-4, 4e-3, 1e-3)), 7e-4, 1e-15);
}


TEST(specimenSurface, invalidGeometryFails)
{
    // Flow along the vertical: no direction along the surface
    EXPECT_THROW
    (
        specimenSurface(c, R, vector(0, 0, 1), vector(0, 0, 1)),
        Foam::error
    );
    EXPECT_THROW
    (
        specimenSurface(c, 0, vector(1, 0, 0), vector(0, 0, 1)),
        Foam::error
    );
    EXPECT_THROW
    (
        specimenSurface(c, R, vector(1, 0, 0), vector(0, 0, 1), 0),
        Foam::error
    );

    dictionary dict;
    dict.add("nTopGrains", 0);
    EXPECT_THROW(specimenSurface{dict}, Foam::error);
}


TEST(specimenSurface, dictionaryDefaultsAreTheEfaTutorial)
{
    const specimenSurface s{dictionary()};
    EXPECT_EQ(s.centre(), point(1.3, 0.025, 0));
    EXPECT_EQ(s.radius(), 0.005);
    EXPECT_EQ(s.nWindows(), 3);
    EXPECT_EQ(s.nTopGrains(), 5);
    EXPECT_EQ(s.flowDirection(), vector(1, 0, 0));
    EXPECT_EQ(s.verticalDirection(), vector(0, 0, 1));
}


TEST(specimenSurface, region)
{
    const specimenSurface s(efa());     // depth 10 mm, regionTop 2 mm
    EXPECT_TRUE(s.inRegion(at(0, 0, 0)));
    EXPECT_TRUE(s.inRegion(at(0, 0, 1.9e-3)));
    EXPECT_FALSE(s.inRegion(at(0, 0, 2.1e-3)));     // carried by the flow
    EXPECT_TRUE(s.inRegion(at(0, 0, -9.9e-3)));
    EXPECT_FALSE(s.inRegion(at(0, 0, -10.1e-3)));   // below the tube
    EXPECT_FALSE(s.inRegion(at(5.1e-3, 0, 0)));     // beside the disc
}


TEST(specimenSurface, meanOfHighest)
{
    const scalarList v({1, 5, 3, 4, 2});
    EXPECT_DOUBLE_EQ(specimenSurface::meanOfHighest(v, 1), 5);
    EXPECT_DOUBLE_EQ(specimenSurface::meanOfHighest(v, 2), 4.5);
    EXPECT_DOUBLE_EQ(specimenSurface::meanOfHighest(v, 3), 4);
    EXPECT_DOUBLE_EQ(specimenSurface::meanOfHighest(v, 10), 3);
    EXPECT_DOUBLE_EQ(specimenSurface::meanOfHighest(scalarList(), 3), 0);
}


// A square lattice of grains d = 1 mm, spacing 1.1 mm, centres at
// h = 0.5 mm (tops at the 1 mm protrusion), inside the disc
// (r + d/2 <= R); returns the count per window
labelList lattice
(
    DynamicList<point>& x,
    DynamicList<scalar>& d,
    const scalar hCentre
)
{
    labelList n(3, Zero);
    for (label i = -4; i <= 4; ++i)
    {
        for (label j = -4; j <= 4; ++j)
        {
            const scalar s = 1.1e-3*i, y = 1.1e-3*j;
            if (sqr(s) + sqr(y) <= sqr(R - 0.5e-3))
            {
                x.append(at(s, y, hCentre));
                d.append(1e-3);
                ++n[s < -R/3 ? 0 : (s < R/3 ? 1 : 2)];
            }
        }
    }
    return n;
}


TEST(specimenSurface, flatLatticeHasTheProtrusionHeight)
{
    const specimenSurface s(efa());
    DynamicList<point> x;
    DynamicList<scalar> d;
    const labelList n(lattice(x, d, 0.5e-3));

    const scalarList h(s.surfaceHeights(x, d));
    ASSERT_EQ(h.size(), 3);
    for (const scalar hi : h)
    {
        EXPECT_NEAR(hi, 1e-3, 1e-12);
    }
    const labelList count(s.windowCounts(x));
    EXPECT_EQ(count, n);
    // Columns s = -4.4 .. -2.2 mm, -1.1 .. 1.1 mm, 2.2 .. 4.4 mm
    EXPECT_EQ(n[0] + n[1] + n[2], x.size());
    EXPECT_EQ(n[0], n[2]);
}


TEST(specimenSurface, strayGrainDeepLayerPitAndEmptyWindow)
{
    // Two layers: the lattice at h = 0.5 mm over one at h = -0.6 mm; then
    // front window: a stray grain on top (top at 2.0 mm): with k = 5 the
    // height is (2.0 + 4*1.0)/5 = 1.2 mm;
    // middle window: its top layer removed: the lower layer's top, -0.1 mm;
    // back window: empty but for a grain carried above the region (centre
    // 2.5 mm > regionTop 2 mm): the bottom of the specimen, -depth.
    const specimenSurface s(efa());
    DynamicList<point> x0;
    DynamicList<scalar> d0;
    lattice(x0, d0, 0.5e-3);
    lattice(x0, d0, -0.6e-3);

    DynamicList<point> x;
    DynamicList<scalar> d;
    forAll(x0, i)
    {
        const label w = s.window(x0[i]);
        const scalar h = s.height(x0[i]);
        if ((w == 1 && h > 0) || w == 2)
        {
            continue;
        }
        x.append(x0[i]);
        d.append(d0[i]);
    }
    x.append(at(-3e-3, 0.3e-3, 1.5e-3));
    d.append(1e-3);
    x.append(at(3e-3, 0, 2.5e-3));
    d.append(1e-3);

    const scalarList h(s.surfaceHeights(x, d));
    EXPECT_NEAR(h[0], 1.2e-3, 1e-12);
    EXPECT_NEAR(h[1], -0.1e-3, 1e-12);
    EXPECT_NEAR(h[2], -s.depth(), 1e-12);
    EXPECT_EQ(s.windowCounts(x)[2], 0);
}


TEST(specimenSurface, roughTopOfKnownValues)
{
    // One window (N = 1) with grains of tops 0.2, 0.4, ..., 2.0 mm (centre
    // below regionTop for all): k = 3 gives (2.0 + 1.8 + 1.6)/3 = 1.8 mm,
    // k = 20 the mean of all, 1.1 mm.
    DynamicList<point> x;
    DynamicList<scalar> d;
    for (label i = 1; i <= 10; ++i)
    {
        const scalar top = 0.2e-3*i;
        d.append(0.8e-3);
        x.append(at(0.3e-3*(i - 5), 0, top - 0.4e-3));
    }
    const specimenSurface s3
    (
        c, R, vector(1, 0, 0), vector(0, 0, 1), 1, 1e-2, 2e-3, 3
    );
    const specimenSurface s20
    (
        c, R, vector(1, 0, 0), vector(0, 0, 1), 1, 1e-2, 2e-3, 20
    );
    EXPECT_NEAR(s3.surfaceHeights(x, d)[0], 1.8e-3, 1e-12);
    EXPECT_NEAR(s20.surfaceHeights(x, d)[0], 1.1e-3, 1e-12);
}


// ************************************************************************* //
