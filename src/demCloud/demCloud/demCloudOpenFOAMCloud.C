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
    demCloud's OpenFOAM-cloud output: the grains as an OpenFOAM
    Cloud<passiveParticle> ('coordinates' geometry, 'positions',
    'inMesh', cloudProperties), as foamToVTK and ParaView read it, and the
    grains each processor writes (see demCloudIO.C).

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "Pstream.H"
#include "UIndirectList.H"
#include "OSspecific.H"
#include "Time.H"
#include "polyMesh.H"
#include "IOField.H"
#include "OFstream.H"
#include "passiveParticle.H"
#include "polyMeshTetDecomposition.H"
#include "cloud.H"
#include "treeDataCell.H"
#include "indexedOctree.H"

// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Write a list into the given instance (grainStorage::writeList)
template<class Type>
void writeField
(
    const Foam::Time& runTime,
    const Foam::word& instance,
    const Foam::fileName& local,
    const Foam::word& name,
    const Foam::UList<Type>& values
)
{
    Foam::grainStorage::writeList(runTime, instance, local, name, values);
}


//- Barycentric coordinates of x in the particle tet 'tet' of the mesh
//  (vertices: cell centre, face triangle), as particle::position() uses
//  them: x = (1 - b - c - d) centre + b base + c vertex1 + d vertex2.
//  Valid (some negative) outside the tet. False for a degenerate tet.
bool tetCoordinates
(
    const Foam::polyMesh& mesh,
    const Foam::tetIndices& tet,
    const Foam::point& x,
    Foam::barycentric& y
)
{
    using namespace Foam;
    const triFace tri(tet.faceTriIs(mesh));
    const pointField& pts = mesh.points();
    const point& centre = mesh.cellCentres()[tet.cell()];
    const vector e1(pts[tri[0]] - centre);
    const vector e2(pts[tri[1]] - centre);
    const vector e3(pts[tri[2]] - centre);
    const vector c23(e2 ^ e3);
    const vector c31(e3 ^ e1);
    const vector c12(e1 ^ e2);
    const scalar detM = e1 & c23;
    const scalar scale = mag(e1)*mag(e2)*mag(e3);
    if (!(mag(detM) > 1e-12*scale))
    {
        return false;
    }
    const vector r(x - centre);
    const scalar b = (r & c23)/detM;
    const scalar c = (r & c31)/detM;
    const scalar d = (r & c12)/detM;
    y = barycentric(1 - b - c - d, b, c, d);
    return true;
}



template<class Type>
Foam::List<Type> pick
(
    const Foam::UList<Type>& values,
    const Foam::labelUList& sel
)
{
    return Foam::List<Type>(Foam::UIndirectList<Type>(values, sel));
}


} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCloud::writePositions
(
    const word& instance,
    const UList<point>& points,
    const labelUList& cells
) const
{
    const IOobject io
    (
        "positions",
        instance,
        "lagrangian"/name_,
        time_,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
    OFstream os(io.objectPath());
    os.precision(17);
    io.writeHeader(os, "Cloud<passiveParticle>");
    os  << nl << points.size() << nl << token::BEGIN_LIST << nl;
    forAll(points, i)
    {
        os  << points[i] << token::SPACE << cells[i] << nl;
    }
    os  << token::END_LIST << nl;
    IOobject::writeEndDivider(os);
}


Foam::labelList Foam::demCloud::ownedGrains(labelList& cells) const
{
    const label n = size();
    cells.setSize(n);
    cells = -1;
    if (meshPtr_)
    {
        forAll(x_, i)
        {
            cells[i] = meshPtr_->findCell(x_[i]);
        }
    }
    if (!Pstream::parRun())
    {
        return identity(n);
    }
    if (decomp_.valid())
    {
        // The decomposed cloud: each processor writes the grains it owns
        cells.setSize(nOwned_);
        return identity(nOwned_);
    }

    // The lowest processor whose mesh holds the centre owns the grain; a
    // grain in no processor's mesh belongs to the master
    labelList owner(n);
    forAll(owner, i)
    {
        owner[i] = cells[i] >= 0 ? Pstream::myProcNo() : Pstream::nProcs();
    }
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);
    DynamicList<label> owned(n);
    forAll(owner, i)
    {
        if
        (
            owner[i] == Pstream::myProcNo()
         || (owner[i] == Pstream::nProcs() && Pstream::master())
        )
        {
            owned.append(i);
        }
    }
    return labelList(std::move(owned));
}


void Foam::demCloud::writeOpenFOAMCloud
(
    const word& instance,
    const labelUList& sel,
    const labelUList& cellOf
) const
{
    const polyMesh& mesh = *meshPtr_;
    const fileName local("lagrangian"/name_);
    const label n = sel.size();

    // Every grain, in storage order: a grain inside the mesh in the tet
    // that contains it (all coordinates >= 0), a grain outside the mesh
    // (the specimen tube below the channel) in the best tet of the nearest
    // cell with coordinates extrapolated beyond the tet (some < 0), so
    // that particle::position() - what foamToVTK shows - is the grain's
    // position in both cases
    labelList cells(n, -1);
    labelList inMesh(n, 0);
    List<barycentric> coords(n, barycentric(1, 0, 0, 0));
    List<tetIndices> tets(n);
    label nOutside = 0;
    scalar maxError = 0;
    forAll(sel, i)
    {
        const point& xi = x_[sel[i]];
        label celli = cellOf[sel[i]];
        if (celli >= 0)
        {
            inMesh[i] = 1;
        }
        else
        {
            ++nOutside;
            celli = mesh.cellTree().findNearest(xi, sqr(GREAT)).index();
            if (celli < 0)
            {
                celli = mesh.findNearestCell(xi);
            }
        }
        cells[i] = celli;

        scalar bestMin = -GREAT;
        for
        (
            const tetIndices& tet
          : polyMeshTetDecomposition::cellTetIndices(mesh, celli)
        )
        {
            barycentric y;
            if (tetCoordinates(mesh, tet, xi, y) && cmptMin(y) > bestMin)
            {
                bestMin = cmptMin(y);
                coords[i] = y;
                tets[i] = tet;
            }
        }

        const passiveParticle p
        (
            mesh, coords[i], tets[i].cell(), tets[i].face(), tets[i].tetPt()
        );
        maxError = max(maxError, mag(p.position() - xi));
    }

    if (debug || maxError > 1e-9)
    {
        Pout<< "demCloud " << name_ << ": wrote " << n << " grains ("
            << nOutside << " outside the mesh) in lagrangian/" << name_
            << ", max position error " << maxError << " m" << endl;
    }

    {
        const IOobject io
        (
            "coordinates",
            instance,
            local,
            time_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        );
        OFstream os(io.objectPath());
        os.precision(17);
        io.writeHeader(os, "Cloud<passiveParticle>");
        os  << nl << n << nl << token::BEGIN_LIST << nl;
        forAll(coords, i)
        {
            // OpenFOAM's own writer of the line
            passiveParticle
            (
                mesh,
                coords[i],
                tets[i].cell(),
                tets[i].face(),
                tets[i].tetPt()
            ).writeCoordinates(os);
            os  << nl;
        }
        os  << token::END_LIST << nl;
        IOobject::writeEndDivider(os);
    }

    if (particle::writeLagrangianPositions)
    {
        writePositions(instance, pick(x_, sel), cells);
    }

    writeField<label>(time_, instance, local, "inMesh", inMesh);

    // uniform/lagrangian/<name>/cloudProperties, as
    // Cloud::writeCloudUniformProperties (this processor's entry)
    {
        IOdictionary props
        (
            IOobject
            (
                "cloudProperties",
                instance,
                "uniform"/cloud::prefix/name_,
                time_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        props.add
        (
            "geometry",
            cloud::geometryTypeNames[cloud::geometryType::COORDINATES]
        );
        dictionary procDict;
        procDict.add("particleCount", n);
        props.add
        (
            word("processor" + Foam::name(Pstream::myProcNo())), procDict
        );
        mkDir(props.objectPath().path());
        OFstream os(props.objectPath());
        props.writeHeader(os);
        props.dictionary::write(os, false);
        IOobject::writeEndDivider(os);
    }
}

// ************************************************************************* //
