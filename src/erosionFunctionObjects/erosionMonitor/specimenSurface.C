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

#include "specimenSurface.H"
#include "dictionary.H"
#include "error.H"
#include "DynamicList.H"

#include <algorithm>
#include <functional>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::point Foam::specimenSurface::centreDefault(1.3, 0.025, 0);

constexpr Foam::scalar Foam::specimenSurface::radiusDefault;
constexpr Foam::label Foam::specimenSurface::nWindowsDefault;
constexpr Foam::scalar Foam::specimenSurface::depthDefault;
constexpr Foam::scalar Foam::specimenSurface::regionTopDefault;
constexpr Foam::label Foam::specimenSurface::nTopGrainsDefault;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::specimenSurface::specimenSurface
(
    const point& centre,
    const scalar radius,
    const vector& flowDirection,
    const vector& verticalDirection,
    const label nWindows,
    const scalar depth,
    const scalar regionTop,
    const label nTopGrains
)
:
    centre_(centre),
    radius_(radius),
    flow_(Zero),
    vertical_(Zero),
    nWindows_(nWindows),
    depth_(depth),
    regionTop_(regionTop),
    nTopGrains_(nTopGrains)
{
    if
    (
        !(radius_ > 0) || nWindows_ < 1 || !(depth_ >= 0)
     || !(regionTop_ > -depth_) || nTopGrains_ < 1
    )
    {
        FatalErrorInFunction
            << "needs radius > 0, nWindows >= 1, depth >= 0,"
            << " regionTop > -depth and nTopGrains >= 1, not " << radius_
            << ", " << nWindows_ << ", " << depth_ << ", " << regionTop_
            << ", " << nTopGrains_ << exit(FatalError);
    }

    if (mag(verticalDirection) < VSMALL)
    {
        FatalErrorInFunction
            << "vertical direction is zero" << exit(FatalError);
    }
    vertical_ = verticalDirection/mag(verticalDirection);

    flow_ = flowDirection - (flowDirection & vertical_)*vertical_;
    if (mag(flow_) < 1e-6*mag(flowDirection) || mag(flowDirection) < VSMALL)
    {
        FatalErrorInFunction
            << "flow direction " << flowDirection
            << " has no component normal to the vertical direction "
            << verticalDirection << exit(FatalError);
    }
    flow_ /= mag(flow_);
}


Foam::specimenSurface::specimenSurface(const dictionary& dict)
:
    specimenSurface
    (
        dict.getOrDefault<point>("centre", centreDefault),
        dict.getCheckOrDefault<scalar>
        (
            "radius", radiusDefault, [](const scalar x) { return x > 0; }
        ),
        dict.getOrDefault<vector>("flowDirection", vector(1, 0, 0)),
        dict.getOrDefault<vector>("verticalDirection", vector(0, 0, 1)),
        dict.getCheckOrDefault<label>
        (
            "nWindows", nWindowsDefault, [](const label n) { return n >= 1; }
        ),
        dict.getCheckOrDefault<scalar>
        (
            "depth", depthDefault, [](const scalar x) { return x >= 0; }
        ),
        dict.getOrDefault<scalar>("regionTop", regionTopDefault),
        dict.getCheckOrDefault<label>
        (
            "nTopGrains",
            nTopGrainsDefault,
            [](const label n) { return n >= 1; }
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::specimenSurface::height(const point& x) const
{
    return (x - centre_) & vertical_;
}


Foam::label Foam::specimenSurface::window(const point& x) const
{
    const vector dx(x - centre_);
    const vector lateral(dx - (dx & vertical_)*vertical_);
    if (magSqr(lateral) > sqr(radius_))
    {
        return -1;
    }

    const scalar s = dx & flow_;
    const label i = label(std::floor((s + radius_)/(2*radius_)*nWindows_));
    return max(label(0), min(nWindows_ - 1, i));
}


bool Foam::specimenSurface::inRegion(const point& x) const
{
    const scalar h = height(x);
    return window(x) >= 0 && h >= -depth_ && h <= regionTop_;
}


Foam::scalar Foam::specimenSurface::meanOfHighest
(
    scalarList values,
    const label k
)
{
    if (values.empty())
    {
        return 0;
    }
    const label n = min(k, values.size());
    std::partial_sort
    (
        values.begin(),
        values.begin() + n,
        values.end(),
        std::greater<scalar>()
    );
    scalar sum = 0;
    for (label j = 0; j < n; ++j)
    {
        sum += values[j];
    }
    return sum/n;
}


Foam::scalarList Foam::specimenSurface::surfaceHeights
(
    const UList<point>& positions,
    const UList<scalar>& diameters
) const
{
    List<DynamicList<scalar>> tops(nWindows_);
    forAll(positions, i)
    {
        if (inRegion(positions[i]))
        {
            tops[window(positions[i])].append
            (
                height(positions[i]) + 0.5*diameters[i]
            );
        }
    }

    scalarList h(nWindows_, -depth_);
    forAll(tops, wi)
    {
        if (tops[wi].size())
        {
            h[wi] = meanOfHighest(tops[wi], nTopGrains_);
        }
    }
    return h;
}


Foam::labelList Foam::specimenSurface::windowCounts
(
    const UList<point>& positions
) const
{
    labelList n(nWindows_, Zero);
    for (const point& x : positions)
    {
        if (inRegion(x))
        {
            ++n[window(x)];
        }
    }
    return n;
}


// ************************************************************************* //
