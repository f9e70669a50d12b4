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
    demCloud's restart read (readCloud: which cloud of a serial or
    decomposed case is read, the gathering of the processors' parts, the
    checks, the state and the contact history; the files are described
    in demCloudIO.C) and the initialParticles table. (About 550 lines:
    readCloud chooses among the five sources of a serial or decomposed
    cloud, one decision kept in one function.)

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "IFstream.H"
#include "Pstream.H"
#include "OSspecific.H"
#include "Time.H"
#include "IOField.H"
#include "OStringStream.H"
#include <sstream>
#include <algorithm>
#include <initializer_list>

// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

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
    ordered_ = state.getOrDefault<bool>("spatialOrder", false);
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

    // A decomposed cloud's history: each processor wrote its own grains'
    // pairs (a pair across a boundary by both): all of them, sorted by the
    // ids, one entry per pair
    if (state.getOrDefault<bool>("decomposed", false))
    {
        gatherDecomposedHistory
        (
            instance, writerProcs(stateFile), pairIds, shear, rolling, chi,
            bonds, wallIds, wallShear, wallRolling, wallChi, wallBonds
        );
    }

    // The bond states read: none, intact or broken; a grain-wall bond is
    // never made (cement() bonds touching grain pairs only) and the wall
    // contacts' law has no intact-bond branch, so an intact one is a bad file
    auto checkBonds = [&](const List<label>& states, const word& file)
    {
        const bool wall = (file == "wallBond");
        forAll(states, s)
        {
            const label b = states[s];
            const bool intact =
                (b == label(contactHistory::bondState::intact));
            if
            (
                b < label(contactHistory::bondState::none)
             || b > label(contactHistory::bondState::broken)
             || (wall && intact)
            )
            {
                const fileName f(time_.path()/instance/uniformLocal/file);
                FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, f)
                    << "The contact history file " << f << ": entry " << s
                    << " has bond state " << b << " ("
                    << (wall && intact ? "an intact grain-wall bond:"
                        " none are made, the wall law has none"
                      : "not 0 none, 1 intact or 2 broken") << ")"
                    << exit(FatalIOError);
            }
        }
    };
    checkBonds(bonds, "contactBond");
    checkBonds(wallBonds, "wallBond");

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
                contactHistory h(neighbours_.history(pairs_[k]));
                h.shearDisplacement = shear[s];
                h.rollingTorque = rolling[s];
                h.bondCohesionEnergyDensity = chi[s];
                h.bond = contactHistory::bondState(bonds[s]);
                neighbours_.setHistory(pairs_[k], h);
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


void Foam::demCloud::gatherDecomposedHistory
(
    const word& instance,
    const label nWriters,
    List<label>& pairIds,
    List<vector>& shear,
    List<vector>& rolling,
    List<scalar>& chi,
    List<label>& bonds,
    List<label>& wallIds,
    List<vector>& wallShear,
    List<vector>& wallRolling,
    List<scalar>& wallChi,
    List<label>& wallBonds
) const
{
    const fileName uniformLocal("uniform"/name_);
    if (Pstream::parRun())
    {
        grainStorage::gatherAll(pairIds);
        grainStorage::gatherAll(shear);
        grainStorage::gatherAll(rolling);
        grainStorage::gatherAll(chi);
        grainStorage::gatherAll(bonds);
        grainStorage::gatherAll(wallIds);
        grainStorage::gatherAll(wallShear);
        grainStorage::gatherAll(wallRolling);
        grainStorage::gatherAll(wallChi);
        grainStorage::gatherAll(wallBonds);
    }
    else if (nWriters > 1)
    {
        // Serial: the processors' own files if they are there (the case's
        // uniform/ is a copy of processor0's)
        bool all = true;
        for (label k = 0; k < nWriters; ++k)
        {
            all = all && isFile
            (
                processorDir(time_, k, instance, uniformLocal)/"contactPairs"
            );
        }
        if (!all)
        {
            WarningInFunction
                << "The cloud of " << instance << " was written decomposed on "
                << nWriters << " processors and not all processor*/"
                << instance << "/" << uniformLocal << " are there: the"
                << " contact history of the other processors' grains starts"
                << " from zero" << endl;
            return;
        }
        auto readAll = [&](const word& name, auto& values)
        {
            typedef typename std::decay<decltype(values)>::type listType;
            listType all;
            for (label k = 0; k < nWriters; ++k)
            {
                listType part;
                grainStorage::readListFile
                (
                    time_,
                    processorDir(time_, k, instance, uniformLocal)/name,
                    part
                );
                all.append(part);
            }
            values.transfer(all);
        };
        readAll("contactPairs", pairIds);
        readAll("contactShear", shear);
        readAll("contactRolling", rolling);
        readAll("contactBondChi", chi);
        readAll("contactBond", bonds);
        readAll("wallContacts", wallIds);
        readAll("wallShear", wallShear);
        readAll("wallRolling", wallRolling);
        readAll("wallBondChi", wallChi);
        readAll("wallBond", wallBonds);
    }

    // Sorted by the key pair, one entry per key (the copies of a pair
    // across a boundary are equal)
    auto sortUnique = [](List<label>& ids, auto&... lists)
    {
        const label n = ids.size()/2;
        labelList order(identity(n));
        std::stable_sort
        (
            order.begin(),
            order.end(),
            [&](const label a, const label b)
            {
                return
                    ids[2*a] < ids[2*b]
                 || (ids[2*a] == ids[2*b] && ids[2*a + 1] < ids[2*b + 1]);
            }
        );
        DynamicList<label> keep(n);
        for (const label k : order)
        {
            if
            (
                keep.empty()
             || ids[2*k] != ids[2*keep.last()]
             || ids[2*k + 1] != ids[2*keep.last() + 1]
            )
            {
                keep.append(k);
            }
        }
        List<label> newIds(2*keep.size());
        forAll(keep, s)
        {
            newIds[2*s] = ids[2*keep[s]];
            newIds[2*s + 1] = ids[2*keep[s] + 1];
        }
        ids.transfer(newIds);
        auto pick = [&](auto& values)
        {
            typename std::decay<decltype(values)>::type picked(keep.size());
            forAll(keep, s)
            {
                picked[s] = values[keep[s]];
            }
            values.transfer(picked);
        };
        (void)std::initializer_list<int>{(pick(lists), 0)...};
    };
    sortUnique(pairIds, shear, rolling, chi, bonds);
    sortUnique(wallIds, wallShear, wallRolling, wallChi, wallBonds);
}


void Foam::demCloud::readInitialParticles(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'initialParticles': cannot open " << file
            << exit(FatalIOError);
    }
    // Quartz, 2650 kg/m3 (CRC Handbook of Chemistry and Physics)
    const scalar rhoDefault =
        checkedEntry(dict_, "density", 2650, 0, true, "the grain density [kg/m3]");
    string line;
    label lineNo = 0;
    while (is.getLine(line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != string::npos)
        {
            line.resize(hash);
        }
        std::istringstream ls(line);
        scalar x, y, z, d;
        if (!(ls >> x))
        {
            continue;
        }
        if (!(ls >> y >> z >> d) || d <= 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'initialParticles': " << file << " line " << lineNo
                << ": expected 'x y z d [rho] [Ux Uy Uz]' with d > 0"
                << exit(FatalIOError);
        }
        scalar rho = rhoDefault;
        if (ls >> rho && !(rho > 0))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'initialParticles': " << file << " line " << lineNo
                << ": density rho = " << rho << " must be > 0"
                << exit(FatalIOError);
        }
        else if (!ls)
        {
            // no density column: the default
            rho = rhoDefault;
        }
        vector U(Zero);
        ls >> U.x() >> U.y() >> U.z();
        const label i = addParticle(vector(x, y, z), d, rho);
        v_[i] = U;
    }
}



// ************************************************************************* //
