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
    Cloud I/O. <time>/lagrangian/<name>/ holds, for every grain (in storage
    order, all files of the same length):
    - coordinates: the cloud as OpenFOAM v1912 writes a Cloud
      (IOPosition, 'coordinates' geometry: '(a b c d) celli tetFacei
      tetPti', barycentric in a tet of the cell, each line written by
      particle::writeCoordinates), with
      <time>/uniform/lagrangian/<name>/cloudProperties ('geometry
      coordinates;'). This is what v1912's foamToVTK and paraFoam's reader
      read (Cloud<passiveParticle>: without cloudProperties, or with
      'geometry coordinates', it reads 'coordinates' and ignores
      'positions'). A grain inside the mesh is in the tet that contains it;
      a grain outside the CFD mesh (the specimen tube below the channel
      bottom) is in the best tet of the nearest cell with coordinates
      extrapolated beyond it (some negative), so that particle::position(),
      what foamToVTK shows, is still the grain's position (to round-off).
      Such a cloud is for post-processing: OpenFOAM particle tracking is
      never run on it.
    - positions: the v1706 format ('(x y z) celli'), written when
      particle::writeLagrangianPositions (InfoSwitch, default 1), as
      OpenFOAM does, for ParaView's built-in reader (which reads the
      coordinates as written); celli is the cell that contains the grain
      or, outside the mesh, the nearest cell.
    - inMesh: 1 if the grain is inside this processor's mesh, 0 if not.
    - d, rho, U, omega, origId: for post-processing (point fields in
      foamToVTK) and the restart.
    - demPosition, demId, demMaterial, demFrozen, demForce, demTorque: the
      exact state for the restart.
    Without a mesh (DEM-only, efaPrepareSpecimen -noMesh) there are no
    tets: only positions (celli = -1) and the fields are written, no
    coordinates, inMesh or cloudProperties (foamToVTK needs a mesh; a run
    with the mesh from that time writes the full cloud at its next write).
    In parallel the DEM is replicated (every processor holds every grain)
    but each grain is written once: processorN/<time> holds the grains
    whose centre is in processor N's cells and in no lower processor's
    (grains in no processor's mesh: processor0, inMesh 0), so
    reconstructPar -lagrangian, foamToVTK -parallel and a serial
    continuation see every grain once. demCloudState records the number of
    processors that wrote (nProcs) and whether a coupled run did (coupled).
    The restart reads only the fields (demPosition etc.), never the
    coordinates or positions; every processor gathers the whole cloud.
    The OpenFOAM utilities rewrite the fields at the case's
    writePrecision: a parallel run started from decomposePar's parts of a
    serial cloud reads the case's own cloud of that time instead (17
    digits, the same grains), a serial run started from reconstructPar's
    cloud of an N-processor run reads processor0..N-1's if they are there.
    What is read is checked (FatalIOError naming the file): every
    per-grain list as long as demId, no id twice (an older reconstructPar
    gave every grain once per processor), finite values, d and rho > 0,
    material index and frozen flag valid. checkCoupledStart() checks a
    coupled start: no grain, a grain outside the domain (that the removal
    criteria would remove at the first step and count as eroded; a grain
    outside the CFD mesh is not a fault: the EFA specimen's tube is below
    the mesh), two grains overlapping by more than maxInitialOverlap.
    <time>/uniform/<name>/ holds the contact history (pair ids, springs,
    bonds) and demCloudState (clock, counters, pistons). Everything is
    written with 17 significant digits, so a restart continues bitwise as
    the uninterrupted run.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "IFstream.H"
#include "Pstream.H"
#include "UIndirectList.H"
#include "OSspecific.H"
#include "Time.H"
#include "polyMesh.H"
#include "IOField.H"
#include "OFstream.H"
#include "OStringStream.H"
#include <algorithm>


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


} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCloud::write(const word& inst) const
{
    const word instance(inst.empty() ? time_.timeName() : inst);
    const fileName local("lagrangian"/name_);
    const fileName uniformLocal("uniform"/name_);
    const label n = size();

    const unsigned oldPrecision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(17);

    mkDir(time_.path()/instance/local);
    mkDir(time_.path()/instance/uniformLocal);

    // The grains this processor owns (all in serial): in parallel each
    // grain is written once, by the lowest processor whose mesh holds it
    // (a grain in no processor's mesh by the master), so that
    // reconstructPar, foamToVTK -parallel and a serial continuation see
    // every grain once. readCloud gathers them back on every processor.
    labelList cellOf;
    const labelList sel(ownedGrains(cellOf));
    const label nOwned = sel.size();

    // The OpenFOAM cloud: coordinates (and positions), as Cloud::write
    if (meshPtr_)
    {
        writeOpenFOAMCloud(instance, sel, cellOf);
    }
    else
    {
        // Without a mesh: positions with celli = -1 (no barycentric
        // coordinates without tets; foamToVTK needs a mesh anyway)
        writePositions
        (
            instance,
            List<vector>(UIndirectList<vector>(x_, sel)),
            labelList(nOwned, -1)
        );
    }

    // The per-grain restart fields (demGrains)
    writeGrains(time_, instance, local, sel);

    // The contact history (uniform/, not lagrangian/: every processor
    // writes all of it, the DEM being replicated; reconstructPar copies
    // processor0's) keyed by ids
    // Contact history with a non-default state, of the grain pairs and of
    // the grain-wall pairs: the files are named <prefix>Shear, ... and
    // the pairs listed as (id of i, partner) in idsName
    auto writeHistory = [&]
    (
        const auto& entries,
        const auto& partner,
        const word& idsName,
        const word& prefix
    )
    {
        DynamicList<label> ids;
        DynamicList<vector> shear, rolling;
        DynamicList<scalar> chi;
        DynamicList<label> bonds;
        for (const auto& p : entries)
        {
            const contactHistory& h = p.history;
            if
            (
                h.shearDisplacement == vector::zero
             && h.rollingTorque == vector::zero
             && h.bond == contactHistory::bondState::none
            )
            {
                continue;
            }
            ids.append(id_[p.i]);
            ids.append(partner(p));
            shear.append(h.shearDisplacement);
            rolling.append(h.rollingTorque);
            chi.append(h.bondCohesionEnergyDensity);
            bonds.append(label(h.bond));
        }
        writeField<label>(time_, instance, uniformLocal, idsName, ids);
        writeField<vector>(time_, instance, uniformLocal, prefix + "Shear", shear);
        writeField<vector>
        (
            time_, instance, uniformLocal, prefix + "Rolling", rolling
        );
        writeField<scalar>(time_, instance, uniformLocal, prefix + "BondChi", chi);
        writeField<label>(time_, instance, uniformLocal, prefix + "Bond", bonds);
    };

    // The pairs with their whole histories (storage indices)
    DynamicList<pairHistory> fullPairs(pairs_.size());
    for (const pairEntry& p : pairs_)
    {
        fullPairs.append(pairHistory{p.i, p.j, neighbours_.history(p)});
    }
    writeHistory
    (
        fullPairs,
        [&](const pairHistory& p) { return id_[p.j]; },
        "contactPairs",
        "contact"
    );
    writeHistory
    (
        wallPairs_,
        [](const wallEntry& p) { return p.w; },
        "wallContacts",
        "wall"
    );
    writeBondState(instance);   // parallel bonds (demCloudBonds.C)

    // Clock, counters and walls
    {
        IOdictionary state
        (
            IOobject
            (
                "demCloudState",
                instance,
                uniformLocal,
                time_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        state.add("time", demTime_);
        state.add("stepIndex", stepIndex_);
        state.add("nextId", nextId_);
        state.add("nRemoved", removal_.nRemoved());
        state.add("removedMass", removal_.removedMass());
        state.add("initialCount", initialCount_);
        state.add("frozenAll", frozenAll_);
        state.add("size", decomp_.valid() ? nOwned_ : n);
        // the number of processors that share the grains of
        // lagrangian/<name> (readCloud: who wrote the files) and whether a
        // coupled run wrote them (its start checks are not repeated at
        // a restart)
        state.add("nProcs", Pstream::nProcs());
        state.add("coupled", coupled_);
        // a decomposed cloud: each processor wrote the history of its own
        // grains' pairs (readCloud gathers them); absent: replicated
        if (decomp_.valid())
        {
            state.add("decomposed", true);
        }
        // the storage sorted in space (grainOrder spatial): a restart does
        // not sort again
        if (ordered_)
        {
            state.add("spatialOrder", true);
        }
        dictionary wd;
        forAll(walls_.names(), walli)
        {
            if (walls_.isPatch(walli))
            {
                continue;
            }
            dictionary w;
            w.add("point", walls_.point(walli));
            w.add("speed", walls_.speed(walli));
            // A wall without a travel limit has VGREAT left, which at 17
            // digits (1.0000000000000001e+300) OpenFOAM v1912 does not read
            // back (out of range): GREAT (1e15 m) is as unlimited for any
            // wall of a DEM and reads back
            w.add("remaining", min(walls_.remaining(walli), GREAT));
            w.add("travelled", walls_.travelled(walli));
            wd.add(walls_.names()[walli], w);
        }
        state.add("walls", wd);
        OFstream os(state.objectPath());
        os.precision(17);
        state.writeHeader(os);
        state.dictionary::write(os, false);
        IOobject::writeEndDivider(os);
    }

    IOstream::defaultPrecision(oldPrecision);
}


// ************************************************************************* //

