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

#include "dividedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(dividedVoidFraction, 0);
    addToRunTimeSelectionTable(voidFractionModel, dividedVoidFraction, dictionary);
}

constexpr Foam::label Foam::dividedVoidFraction::nParts;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dividedVoidFraction::dividedVoidFraction
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    voidFractionModel(dict, mesh)
{
    // 14 directions: 8 cube diagonals, 6 axes
    FixedList<vector, 14> dirs;
    label n = 0;
    for (const scalar sx : {-1.0, 1.0})
    {
        for (const scalar sy : {-1.0, 1.0})
        {
            for (const scalar sz : {-1.0, 1.0})
            {
                dirs[n++] = vector(sx, sy, sz)/std::sqrt(3.0);
            }
        }
    }
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        vector e(Zero);
        e[cmpt] = 1;
        dirs[n++] = e;
        dirs[n++] = -e;
    }

    const scalar r1 = std::cbrt(8.0/29.0);
    const scalar r2 = std::cbrt(22.0/29.0);
    const scalar c = std::cos(0.25*constant::mathematical::pi);
    const scalar s = std::sin(0.25*constant::mathematical::pi);

    n = 0;
    unitOffsets_[n++] = Zero;
    for (const vector& e : dirs)
    {
        unitOffsets_[n++] = r1*e;
    }
    for (const vector& e : dirs)
    {
        // turned 45 degrees about z
        unitOffsets_[n++] = r2*vector(c*e.x() - s*e.y(), s*e.x() + c*e.y(), e.z());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dividedVoidFraction::cellShares
(
    const point& x,
    const scalar d,
    const label centreCell,
    const label searchHint,
    UList<label>& pointCells,
    DynamicList<label>& cells,
    DynamicList<scalar>& fractions
) const
{
    cells.clear();
    fractions.clear();

    const scalar R = 0.5*d;
    const scalar share = 1.0/nParts;

    // A grain wholly outside this processor's mesh (e.g. deep in the
    // specimen tube below the channel) has no share here
    if (centreCell < 0 && !localBounds_.overlaps(x, sqr(R)))
    {
        pointCells = -1;
        return;
    }

    // Each part's point is first looked for in the cell that held it at
    // the last location (one point-in-cell test: grains move a small part
    // of a cell per CFD step; callgrind, moving step of efaErosion: 95 ->
    // 68 M instructions per location, then 10.5 M with the tets' planes
    // kept by tetPointInCell instead of polyMesh::pointInCell's 4,500
    // instructions a test), then
    // from the cell of the last part found (the parts lie within a grain
    // diameter of each other; a grain whose centre is outside the mesh,
    // e.g. just below the channel bottom, then costs one tree search, not
    // one per part)
    label hint = centreCell >= 0 ? centreCell : searchHint;
    forAll(unitOffsets_, parti)
    {
        const point p = x + R*unitOffsets_[parti];
        const label last = pointCells[parti];
        const label celli =
            (last >= 0 && pointInCell_(p, last))
          ? last
          : findCellNear(p, hint);
        pointCells[parti] = celli;
        if (celli < 0)
        {
            continue;
        }
        hint = celli;

        // Merge with a cell already listed (few entries: linear search)
        label k = cells.find(celli);
        if (k < 0)
        {
            cells.append(celli);
            fractions.append(share);
        }
        else
        {
            fractions[k] += share;
        }
    }
}


// ************************************************************************* //
