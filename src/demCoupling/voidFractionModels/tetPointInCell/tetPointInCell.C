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

#include "tetPointInCell.H"
#include "tetIndices.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(tetPointInCell, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::tetPointInCell::build(const label celli) const
{
    // The tets of polyMeshTetDecomposition::findTet, their normals as
    // tetrahedron::inside computes them
    start_[celli] = tets_.size();
    const point& a = mesh_.cellCentres()[celli];
    scalar radius = GREAT;
    scalar minHeight = GREAT;
    boundBox bb(a, a);
    for (const label facei : mesh_.cells()[celli])
    {
        const face& f = mesh_.faces()[facei];
        for (label tetPti = 1; tetPti < f.size() - 1; ++tetPti)
        {
            const tetPointRef tet = tetIndices(celli, facei, tetPti).tet(mesh_);
            tetPlanes t;
            t.b = tet.b();
            t.c = tet.c();
            t.na = tet.Sa();
            t.na /= (Foam::mag(t.na) + VSMALL);
            t.nb = tet.Sb();
            t.nb /= (Foam::mag(t.nb) + VSMALL);
            t.nc = tet.Sc();
            t.nc /= (Foam::mag(t.nc) + VSMALL);
            t.nd = tet.Sd();
            t.nd /= (Foam::mag(t.nd) + VSMALL);
            tets_.append(t);
            // the centre's distance inside the tet's outer face plane
            radius = min(radius, -((a - t.b) & t.na));
            // the heights of the tet (of each point over its opposite
            // face) and its box
            minHeight = min(minHeight, mag((tet.a() - t.b) & t.na));
            minHeight = min(minHeight, mag((tet.b() - t.c) & t.nb));
            minHeight = min(minHeight, mag((tet.c() - t.b) & t.nc));
            minHeight = min(minHeight, mag((tet.d() - t.b) & t.nd));
            bb.add(tet.b());
            bb.add(tet.c());
            bb.add(tet.d());
        }
    }
    size_[celli] = tets_.size() - start_[celli];
    centre_[celli] = a;
    // (a degenerate tet: no outside test)
    const scalar margin =
        minHeight > SMALL ? 12*SMALL*cmptMax(bb.span())/minHeight : GREAT;
    bounds_[celli] =
        boundBox(bb.min() - margin*vector::one, bb.max() + margin*vector::one);
    radiusSqr_[celli] =
        (size_[celli] && radius > 0) ? sqr((1 - 1e-6)*radius) : 0;
}


bool Foam::tetPointInCell::test(const point& p, const label celli) const
{
    if (start_[celli] < 0)
    {
        build(celli);
    }
    if (magSqr(p - centre_[celli]) < radiusSqr_[celli])
    {
        return true;
    }
    if (!bounds_[celli].contains(p))
    {
        return false;
    }
    const tetPlanes* t = tets_.cdata() + start_[celli];
    const tetPlanes* end = t + size_[celli];
    for (; t != end; ++t)
    {
        // (the order of tetrahedron::inside: faces a, b, c, d)
        if
        (
            ((p - t->b) & t->na) > SMALL
         || ((p - t->c) & t->nb) > SMALL
         || ((p - t->b) & t->nc) > SMALL
         || ((p - t->b) & t->nd) > SMALL
        )
        {
            continue;
        }
        return true;
    }
    return false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tetPointInCell::tetPointInCell(const polyMesh& mesh)
:
    mesh_(mesh),
    centre_(mesh.nCells(), Zero),
    radiusSqr_(mesh.nCells(), Zero),
    bounds_(mesh.nCells()),
    start_(mesh.nCells(), -1),
    size_(mesh.nCells(), 0),
    tets_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::tetPointInCell::operator()(const point& p, const label celli) const
{
    const bool inside = test(p, celli);
    if (debug && inside != mesh_.pointInCell(p, celli))
    {
        FatalErrorInFunction
            << "Point " << p << " in cell " << celli << ": " << inside
            << " here, " << !inside << " by polyMesh::pointInCell"
            << exit(FatalError);
    }
    return inside;
}


// ************************************************************************* //
