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

#include "demWalls.H"
#include "Pstream.H"
#include "contactMaterials.H"
#include "polyMesh.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::demWalls::closestPointOnTriangle
(
    const vector& p,
    const vector& a,
    const vector& b,
    const vector& c
)
{
    const vector ab(b - a);
    const vector ac(c - a);
    const vector ap(p - a);
    const scalar d1 = ab & ap;
    const scalar d2 = ac & ap;
    if (d1 <= 0 && d2 <= 0) return a;

    const vector bp(p - b);
    const scalar d3 = ab & bp;
    const scalar d4 = ac & bp;
    if (d3 >= 0 && d4 <= d3) return b;

    const scalar vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        return a + (d1/(d1 - d3))*ab;
    }

    const vector cp(p - c);
    const scalar d5 = ab & cp;
    const scalar d6 = ac & cp;
    if (d6 >= 0 && d5 <= d6) return c;

    const scalar vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        return a + (d2/(d2 - d6))*ac;
    }

    const scalar va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        return b + ((d4 - d3)/((d4 - d3) + (d5 - d6)))*(c - b);
    }

    const scalar denom = 1/(va + vb + vc);
    return a + ab*(vb*denom) + ac*(vc*denom);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demWalls::demWalls
(
    const dictionary& dict,
    const contactMaterials& materials,
    const polyMesh* meshPtr
)
:
    names_(dict.toc()),
    elements_(),
    speed_(names_.size(), scalar(0)),
    remaining_(names_.size(), scalar(0)),
    travelled_(names_.size(), scalar(0)),
    isPatch_(names_.size(), false),
    start_(names_.size(), label(0)),
    count_(names_.size(), label(0))
{
    forAll(names_, walli)
    {
        const dictionary& wd = dict.subDict(names_[walli]);
        const word type(wd.get<word>("type"));

        const word materialName(wd.getOrDefault<word>("material", "wall"));
        element e;
        e.material = materials.index(materialName);
        e.wall = walli;
        e.radius = VGREAT;
        e.sMin = -VGREAT;
        e.sMax = VGREAT;
        e.p2 = Zero;

        start_[walli] = elements_.size();

        if (type == "plane" || type == "piston")
        {
            e.type = elementType::plane;
            e.p0 = wd.get<vector>("point");
            e.p1 = wd.get<vector>("normal");
            if (mag(e.p1) < SMALL)
            {
                FatalIOErrorInFunction(wd)
                    << "Wall " << names_[walli] << ": zero 'normal'"
                    << exit(FatalIOError);
            }
            e.p1 /= mag(e.p1);
            e.radius = wd.getOrDefault<scalar>("radius", VGREAT);
            elements_.append(e);

            if (type == "piston")
            {
                speed_[walli] = wd.getOrDefault<scalar>("speed", 0);
                remaining_[walli] =
                    wd.getOrDefault<scalar>("travel", VGREAT);
            }
        }
        else if (type == "tube")
        {
            e.type = elementType::tube;
            e.p0 = wd.get<vector>("point");
            e.p1 = wd.get<vector>("axis");
            if (mag(e.p1) < SMALL)
            {
                FatalIOErrorInFunction(wd)
                    << "Wall " << names_[walli] << ": zero 'axis'"
                    << exit(FatalIOError);
            }
            e.p1 /= mag(e.p1);
            e.radius = wd.getCheck<scalar>("radius", scalarMinMax::ge(SMALL));
            e.sMin = wd.get<scalar>("sMin");
            e.sMax = wd.get<scalar>("sMax");
            elements_.append(e);
        }
        else if (type == "patch")
        {
            isPatch_[walli] = true;
            const wordList patchNames(wd.get<wordList>("patches"));
            if (!meshPtr)
            {
                FatalIOErrorInFunction(wd)
                    << "Wall " << names_[walli] << " of type patch needs a "
                    << "CFD mesh (constant/polyMesh); none was given"
                    << exit(FatalIOError);
            }
            const polyMesh& mesh = *meshPtr;
            const boundBox bounds
            (
                wd.getOrDefault<boundBox>("bounds", mesh.bounds())
            );
            const pointField& pts = mesh.points();

            // The triangles of this processor's part of the patches; in a
            // parallel run every processor then takes all processors'
            // triangles, in processor order, so that the replicated DEM
            // sees the same walls everywhere
            DynamicList<vector> corners;

            for (const word& patchName : patchNames)
            {
                const label patchi = mesh.boundaryMesh().findPatchID(patchName);
                if (patchi < 0)
                {
                    FatalIOErrorInFunction(wd)
                        << "Wall " << names_[walli] << ": entry 'patches' "
                        << "names patch '" << patchName << "', which is not "
                        << "in the mesh. Patches: "
                        << mesh.boundaryMesh().names()
                        << exit(FatalIOError);
                }
                const polyPatch& pp = mesh.boundaryMesh()[patchi];
                forAll(pp, facei)
                {
                    const face& f = pp[facei];
                    const boundBox fbb(pts, f, false);
                    if (!bounds.overlaps(fbb))
                    {
                        continue;
                    }
                    // Fan triangulation from the first point; the wall
                    // normal is two-sided, so the orientation is irrelevant
                    for (label k = 1; k + 1 < f.size(); ++k)
                    {
                        corners.append(pts[f[0]]);
                        corners.append(pts[f[k]]);
                        corners.append(pts[f[k + 1]]);
                    }
                }
            }

            List<pointField> allCorners(Pstream::nProcs());
            allCorners[Pstream::myProcNo()] = corners;
            Pstream::gatherList(allCorners);
            Pstream::scatterList(allCorners);

            e.type = elementType::triangle;
            for (const pointField& procCorners : allCorners)
            {
                for (label k = 0; k + 2 < procCorners.size(); k += 3)
                {
                    e.p0 = procCorners[k];
                    e.p1 = procCorners[k + 1];
                    e.p2 = procCorners[k + 2];
                    elements_.append(e);
                }
            }
        }
        else
        {
            FatalIOErrorInFunction(wd)
                << "Wall " << names_[walli] << ": unknown type '" << type
                << "'; valid types: plane piston tube patch"
                << exit(FatalIOError);
        }

        count_[walli] = elements_.size() - start_[walli];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demWalls::findWall(const word& name) const
{
    return names_.find(name);
}


void Foam::demWalls::setMotion
(
    const label walli,
    const scalar speed,
    scalar travel
)
{
    speed_[walli] = speed;
    remaining_[walli] = travel;
}


void Foam::demWalls::move(const scalar deltaT)
{
    forAll(names_, walli)
    {
        if (isPatch_[walli] || speed_[walli] == 0 || remaining_[walli] <= 0)
        {
            continue;
        }
        element& e = elements_[start_[walli]];
        if (e.type != elementType::plane)
        {
            continue;
        }
        scalar ds = mag(speed_[walli])*deltaT;
        if (ds >= remaining_[walli])
        {
            ds = remaining_[walli];
            remaining_[walli] = 0;
        }
        else
        {
            remaining_[walli] -= ds;
        }
        const scalar signedDs = (speed_[walli] > 0 ? ds : -ds);
        e.p0 += signedDs*e.p1;
        travelled_[walli] += signedDs;
    }
}


void Foam::demWalls::setState
(
    const label walli,
    const vector& point,
    const scalar speed,
    const scalar remaining,
    const scalar travelled
)
{
    elements_[start_[walli]].p0 = point;
    speed_[walli] = speed;
    remaining_[walli] = remaining;
    travelled_[walli] = travelled;
}


// ************************************************************************* //
