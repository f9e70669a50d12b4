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

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::voidFractionModel::voidFractionModel
(
    const dictionary&,
    const polyMesh& mesh
)
:
    mesh_(mesh),
    localBounds_(mesh.points(), false),
    pointInCell_(mesh)
{
    // The tet decomposition that pointInCell and findCell use is built on
    // first use by a parallel exchange: build it here, on every processor
    // at once. Built on demand, a processor whose box holds no grain (so
    // never searches) left the others waiting in that exchange for ever
    // (a 2-rank restart of efaErosion, where the start checks that used
    // to search on every processor are skipped)
    (void)mesh_.tetBasePtIs();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::voidFractionModel::findCellNear
(
    const point& p,
    const label hint
) const
{
    if (hint >= 0)
    {
        if (pointInCell_(p, hint))
        {
            return hint;
        }
        // A sub-point of a grain lies within a grain radius of its centre:
        // nearly always in the centre's cell or a face neighbour
        for (const label nbr : mesh_.cellCells()[hint])
        {
            if (pointInCell_(p, nbr))
            {
                return nbr;
            }
        }
    }
    // Outside this processor's bounding box (e.g. in the specimen tube
    // below the channel, or in another processor's part) no cell here can
    // hold it: skip the tree search
    if (!localBounds_.contains(p))
    {
        return -1;
    }
    return mesh_.findCell(p);
}


// ************************************************************************* //
