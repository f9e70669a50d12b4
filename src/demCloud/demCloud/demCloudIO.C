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


template<class Type>
bool readField
(
    const Foam::Time& runTime,
    const Foam::word& instance,
    const Foam::fileName& local,
    const Foam::word& name,
    Foam::List<Type>& values,
    const bool global = false
)
{
    Foam::IOobject io
    (
        name,
        instance,
        local,
        runTime,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
    if (global && Foam::Pstream::parRun())
    {
        // The file of the undecomposed case, header then list
        // (typeHeaderOk ignores the global flag of an IOField in v1912)
        const Foam::fileName file(runTime.globalPath()/instance/local/name);
        if (!Foam::isFile(file))
        {
            return false;
        }
        Foam::IFstream is(file);
        if (!io.readHeader(is))
        {
            return false;
        }
        is >> values;
        return true;
    }
    if (!io.typeHeaderOk<Foam::IOField<Type>>(true))
    {
        return false;
    }
    Foam::IOField<Type> fld(io);
    values.transfer(fld);
    return true;
}


//- All processors' lists, concatenated in processor order, on every

//- FatalIOError naming the ids that occur more than once in the sorted
//  ids (what: the files they were read from)
void checkDuplicateIds
(
    const Foam::UList<Foam::label>& sortedIds,
    const Foam::fileName& what
)
{
    Foam::DynamicList<Foam::label> dup;
    Foam::label nDup = 0;
    for (Foam::label i = 1; i < sortedIds.size(); ++i)
    {
        if (sortedIds[i] == sortedIds[i - 1])
        {
            ++nDup;
            if (dup.empty() || dup.last() != sortedIds[i])
            {
                dup.append(sortedIds[i]);
            }
        }
    }
    if (nDup)
    {
        const Foam::label nShow = Foam::min(dup.size(), Foam::label(20));
        Foam::OStringStream ids;
        for (Foam::label k = 0; k < nShow; ++k)
        {
            ids << ' ' << dup[k];
        }
        Foam::FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, what
        )   << "The grain file " << what << " lists " << dup.size()
            << " grain ids more than once (" << nDup << " extra entries in "
            << sortedIds.size() << "): ids" << ids.str().c_str()
            << (nShow < dup.size() ? " ..." : "") << Foam::nl
            << "    A cloud that an older reconstructPar put together from"
            << " replicated processor clouds holds every grain once per"
            << " processor: reconstruct it again from processor clouds"
            << " written by this version (each processor writes only its"
            << " own grains), or keep one copy of each grain"
            << Foam::exit(Foam::FatalIOError);
    }
}


//  (0: not recorded, a file of an older version; -1: no file)
Foam::label writerProcs(const Foam::fileName& stateFile)
{
    if (!Foam::isFile(stateFile))
    {
        return -1;
    }
    Foam::IFstream is(stateFile);
    const Foam::dictionary dict(is);
    return dict.getOrDefault<Foam::label>("nProcs", 0);
}


//- The folder <case>/processor<k>/<instance>/<local> of a serial run
Foam::fileName processorDir
(
    const Foam::Time& runTime,
    const Foam::label k,
    const Foam::word& instance,
    const Foam::fileName& local
)
{
    return
        runTime.path()/("processor" + Foam::name(k))/instance/local;
}


//- The subset sel of values

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::demCloud::readCloud(const word& instance)
{
    const fileName local("lagrangian"/name_);
    const fileName uniformLocal("uniform"/name_);
    // this processor's folder (processorN/<instance>/... in parallel) and
    // the undecomposed case's
    const fileName here(time_.path()/instance/local);
    const fileName global(time_.globalPath()/instance/local);
    const fileName stateFile(time_.path()/instance/uniformLocal/"demCloudState");

    // Which cloud to read. Every processor holds the whole cloud (the DEM
    // is replicated), so every processor reads or gathers all grains:
    // - serial: the case's folder; if a parallel run of N processors wrote
    //   it (reconstructPar rewrote its grains at the case's writePrecision)
    //   and processor0..N-1 still hold that time, their exact grains
    // - parallel, parts in the processors' folders: gathered. If they were
    //   not written by a run of this number of processors (decomposePar's
    //   parts of a serial cloud, rewritten at the case's writePrecision)
    //   and the case's folder holds the same grains, the case's exact ones
    // - parallel, identical copies (an older version replicated the
    //   cloud): the copy
    // - parallel, nothing in the processors' folders: the case's cloud
    // Every grain file is written with 17 digits by write(): only the
    // OpenFOAM utilities round.
    demGrains g;
    fileName source(here/"demId");
    const bool haveHere = isFile(here/"demId");
    if (!Pstream::parRun())
    {
        if (!haveHere)
        {
            return false;
        }
        g.readGrains(time_, here);
        g.sortById();
        checkDuplicateIds(g.ids(), here/"demId");

        const label nWriters = writerProcs(stateFile);
        if (nWriters > 1)
        {
            bool allParts = true;
            for (label k = 0; k < nWriters; ++k)
            {
                allParts =
                    allParts
                 && isFile(processorDir(time_, k, instance, local)/"demId");
            }
            demGrains parts;
            if (allParts)
            {
                for (label k = 0; k < nWriters; ++k)
                {
                    demGrains part;
                    part.readGrains
                    (
                        time_, processorDir(time_, k, instance, local)
                    );
                    parts.appendGrains(part);
                }
                parts.sortById();
            }
            if (allParts && parts.ids() == g.ids())
            {
                g.transferGrains(parts);
                source = "processor*"/instance/local/"demId";
                Info<< "demCloud " << name_ << ": " << here << " was"
                    << " reconstructed from a run on " << nWriters
                    << " processors: read the processors' grains (17"
                    << " digits) instead" << endl;
            }
            else
            {
                WarningInFunction
                    << "The cloud " << here << " was written by a run on "
                    << nWriters << " processors and reconstructed (at the"
                    << " case's writePrecision); the processors' own grains"
                    << " of time " << instance << " are "
                    << (allParts ? "other grains" : "not all there")
                    << ": the run continues from the reconstructed"
                    << " positions" << endl;
            }
        }
    }
    else
    {
        const label nProcs = Pstream::nProcs();
        if (!returnReduce(haveHere, orOp<bool>()))
        {
            if (!isFile(global/"demId"))
            {
                return false;
            }
            g.readGrains(time_, global);
            source = global/"demId";
            g.sortById();
            checkDuplicateIds(g.ids(), source);
        }
        else
        {
            demGrains part;
            if (haveHere)
            {
                part.readGrains(time_, here);
            }
            List<label> masterIds(part.ids());
            Pstream::scatter(masterIds);
            const bool copies =
                returnReduce(haveHere && part.ids() == masterIds, andOp<bool>());
            if (copies && nProcs > 1 && part.size())
            {
                g.transferGrains(part);
                g.sortById();
                checkDuplicateIds(g.ids(), source);
                Info<< "demCloud " << name_ << ": every processor holds the"
                    << " whole cloud (" << g.size() << " grains, written"
                    << " by an older version)" << endl;
            }
            else
            {
                g.transferGrains(part);
                g.gatherGrains();
                g.sortById();
                source = "processor*"/instance/local/"demId";
                checkDuplicateIds(g.ids(), source);

                label nWriters = writerProcs(stateFile);
                reduce(nWriters, maxOp<label>());
                bool exact = (nWriters == nProcs);
                if (!exact && isFile(global/"demId"))
                {
                    demGrains whole;
                    whole.readGrains(time_, global);
                    whole.sortById();
                    if (whole.ids() == g.ids())
                    {
                        g.transferGrains(whole);
                        source = global/"demId";
                        exact = true;
                        Info<< "demCloud " << name_ << ": the processors"
                            << " hold decomposePar's parts of the case's"
                            << " cloud (rewritten at the case's"
                            << " writePrecision): read the case's "
                            << g.size() << " grains of " << instance
                            << " (17 digits) instead" << endl;
                    }
                }
                if (exact && source != global/"demId")
                {
                    Info<< "demCloud " << name_ << ": gathered the "
                        << g.size() << " grains the " << nProcs
                        << " processors wrote" << endl;
                }
                else if (!exact)
                {
                    WarningInFunction
                        << "Gathered the " << g.size() << " grains that"
                        << " decomposePar shared among the processors: its"
                        << " copy is rounded to the case's writePrecision"
                        << " and the case's own cloud of " << instance
                        << " is not there (or holds other grains), so the"
                        << " run starts from the rounded positions" << endl;
                }
            }
        }
    }

    g.checkGrains
    (
        source.path(),
        law_.materials().names().size(),
        "the 'materials' dictionary"
    );

    // Into the storage; the derived fields from d and rho
    appendGrains(g);
    setDerived();
    for (const label id : id_)
    {
        nextId_ = max(nextId_, id + 1);
    }
    neighbours_.invalidate();
    forcesValid_ = false;

    IOdictionary state
    (
        IOobject
        (
            "demCloudState",
            instance,
            uniformLocal,
            time_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    demTime_ = state.get<scalar>("time");
    stepIndex_ = state.get<label>("stepIndex");
    nextId_ = state.get<label>("nextId");
    removal_.setCounts
    (
        state.get<label>("nRemoved"),
        state.get<scalar>("removedMass")
    );
    initialCount_ = state.get<label>("initialCount");
    frozenAll_ = state.get<bool>("frozenAll");
    readCoupled_ = state.getOrDefault<bool>("coupled", false);
    if (state.found("walls"))
    {
        const dictionary& wd = state.subDict("walls");
        for (const word& wname : wd.toc())
        {
            const label walli = walls_.findWall(wname);
            if (walli < 0)
            {
                continue;
            }
            const dictionary& w = wd.subDict(wname);
            walls_.setState
            (
                walli,
                w.get<vector>("point"),
                w.get<scalar>("speed"),
                w.get<scalar>("remaining"),
                w.get<scalar>("travelled")
            );
        }
    }

    // Contact history, keyed by ids: rebuild the lists and fill it in
    List<label> pairIds, wallIds, bonds, wallBonds;
    List<vector> shear, rolling, wallShear, wallRolling;
    List<scalar> chi, wallChi;
    readField(time_, instance, uniformLocal, "contactPairs", pairIds);
    readField(time_, instance, uniformLocal, "contactShear", shear);
    readField(time_, instance, uniformLocal, "contactRolling", rolling);
    readField(time_, instance, uniformLocal, "contactBondChi", chi);
    readField(time_, instance, uniformLocal, "contactBond", bonds);
    readField(time_, instance, uniformLocal, "wallContacts", wallIds);
    readField(time_, instance, uniformLocal, "wallShear", wallShear);
    readField(time_, instance, uniformLocal, "wallRolling", wallRolling);
    readField(time_, instance, uniformLocal, "wallBondChi", wallChi);
    readField(time_, instance, uniformLocal, "wallBond", wallBonds);

    if (skin_ < 0)
    {
        scalar dMin = VGREAT;
        forAll(d_, i)
        {
            dMin = min(dMin, d_[i]);
        }
        skin_ = (size() ? 0.1*dMin : 1e-4);
    }
    buildLists();

    // ids increase along the storage: indexOf is a binary search

    {
        label k = 0;
        const label nStored = shear.size();
        for (label s = 0; s < nStored; ++s)
        {
            const label i = indexOf(pairIds[2*s]);
            const label j = indexOf(pairIds[2*s + 1]);
            while
            (
                k < pairs_.size()
             && (pairs_[k].i < i || (pairs_[k].i == i && pairs_[k].j < j))
            )
            {
                ++k;
            }
            if (k < pairs_.size() && pairs_[k].i == i && pairs_[k].j == j)
            {
                contactHistory& h = pairs_[k].history;
                h.shearDisplacement = shear[s];
                h.rollingTorque = rolling[s];
                h.bondCohesionEnergyDensity = chi[s];
                h.bond = contactHistory::bondState(bonds[s]);
            }
        }
    }
    {
        label k = 0;
        const label nStored = wallShear.size();
        for (label s = 0; s < nStored; ++s)
        {
            const label i = indexOf(wallIds[2*s]);
            const label w = wallIds[2*s + 1];
            while
            (
                k < wallPairs_.size()
             && (
                    wallPairs_[k].i < i
                 || (wallPairs_[k].i == i && wallPairs_[k].w < w)
                )
            )
            {
                ++k;
            }
            if
            (
                k < wallPairs_.size()
             && wallPairs_[k].i == i && wallPairs_[k].w == w
            )
            {
                contactHistory& h = wallPairs_[k].history;
                h.shearDisplacement = wallShear[s];
                h.rollingTorque = wallRolling[s];
                h.bondCohesionEnergyDensity = wallChi[s];
                h.bond = contactHistory::bondState(wallBonds[s]);
            }
        }
    }

    readBondState(instance);    // parallel bonds (demCloudBonds.C)

    forcesValid_ = true;
    timeStep_.reset();

    Info<< "demCloud " << name_ << ": read " << size() << " grains from "
        << instance << ", t = " << demTime_ << " s, " << shear.size()
        << " contact histories" << endl;

    return true;
}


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

    writeHistory
    (
        pairs_,
        [&](const pairEntry& p) { return id_[p.j]; },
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
        state.add("size", n);
        // the number of processors that share the grains of
        // lagrangian/<name> (readCloud: who wrote the files) and whether a
        // coupled run wrote them (its start checks are not repeated at
        // a restart)
        state.add("nProcs", Pstream::nProcs());
        state.add("coupled", coupled_);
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
            w.add("remaining", walls_.remaining(walli));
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
