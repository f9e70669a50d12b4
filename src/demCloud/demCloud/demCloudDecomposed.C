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
    The decomposed cloud (demCloudProperties 'decomposition decomposed;',
    see demDecomposition): each processor stores the grains it owns,
    [0, nOwned), sorted by id, then its ghosts (the neighbours' grains
    within the halo, in neighbour order). At every list build
    (redistribute): the owned grains whose centre left the slab migrate
    to their new owner with every per-grain field (grainStorage's
    registry: packGrains) and the histories of their grain pairs and
    wall pairs (keyed by the ids), the halo is sent again, and the lists
    are built with the pairs that hold an owned grain, ordered by the
    ids. Between builds the ghosts' positions, velocities and angular
    velocities are refreshed after every drift (demDecomposition::
    refresh).

    A pair across a processor boundary (an owned grain and a ghost) is on
    both processors; each evaluates it for its own grain, the same pair in
    the same orientation (i the lower id) with the same inputs, so both
    give the same force and keep the same history without exchanging it.
    As the pairs are in the serial list's order, the force of a grain is
    summed in the serial order: a decomposed run gives the serial run's
    numbers bit for bit (tests/cases/decomposedDem).

    Counters (contacts, broken bonds) count a pair on the processor that
    owns its lower-id grain and are reduced once per evolve call; the
    removal is decided per grain (ghosts too: the same criterion on the
    same position as their owner's) and counted with a scalar reduce.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "demDecomposition.H"
#include "Time.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "Map.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Write a list of trivially copyable entries as raw bytes
template<class T>
void writeRaw(Foam::Ostream& os, const Foam::UList<T>& list)
{
    os << Foam::label(list.size());
    if (list.size())
    {
        os.write
        (
            reinterpret_cast<const char*>(list.cdata()),
            std::streamsize(list.size()*sizeof(T))
        );
    }
}


//- Append the entries written by writeRaw
template<class T>
void appendRaw(Foam::Istream& is, Foam::DynamicList<T>& list)
{
    Foam::label n = 0;
    is >> n;
    if (n > 0)
    {
        const Foam::label n0 = list.size();
        list.setSize(n0 + n);
        is.read
        (
            reinterpret_cast<char*>(list.data() + n0),
            std::streamsize(n*sizeof(T))
        );
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::readDecompositionSwitch()
{
    const word mode
    (
        dict_.getOrDefault<word>("decomposition", "replicated")
    );
    if (mode != "replicated" && mode != "decomposed")
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'decomposition' " << mode << " in " << dict_.name()
            << ": expected replicated (every processor holds every grain)"
            << " or decomposed (each processor its slab's grains and a"
            << " halo)" << nl << exit(FatalIOError);
    }
    decomposedMode_ = (mode == "decomposed");
    Info<< "demCloud " << name_ << ": decomposition " << mode
        << (dict_.found("decomposition") ? "" : " (default)") << endl;
    if (decomposedMode_ && motion_.valid())
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'decomposition decomposed' in " << dict_.name()
            << ": prescribedMotion is not supported by the decomposed cloud"
            << " yet (its reaction sums over every grain): use"
            << " 'decomposition replicated'" << nl << exit(FatalIOError);
    }
}


void Foam::demCloud::setupDecomposition()
{
    // Every processor holds every grain now (the table or the gathered
    // restart cloud): the slabs from the mesh or the grains, the halo
    // width from the largest grain
    scalar dMax = 0;
    for (const scalar d : d_)
    {
        dMax = max(dMax, d);
    }
    const scalar hMin = dMax + skin_;
    const scalar h = checkedEntry
    (
        dict_, "haloWidth", hMin, hMin, false,
        "the halo width [m] (d_max + skin at least)"
    );
    decomp_.reset(new demDecomposition(dict_, meshPtr_, x_, h));
    nOwned_ = size();
    const label nAll = size();
    redistribute(true);
    Info<< "demCloud " << name_ << ": decomposed, ";
    decomp_->report(Info);
    Info<< "; " << nAll << " grains, " << returnReduce(nOwned_, sumOp<label>())
        << " owned over the processors (processor " << Pstream::myProcNo()
        << ": " << nOwned_ << " owned, " << decomp_->nGhosts()
        << " ghosts)" << endl;
}


void Foam::demCloud::redistribute(const bool initial)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label nOwn = nOwned_;

    // The histories keyed by the ids
    DynamicList<pairHistory> oldPairs;
    DynamicList<wallEntry> oldWalls;
    neighbours_.keyedLists(id_, oldPairs, oldWalls);

    // The coupling arrays of the owned grains (fluid velocity, drag
    // coefficient, fluid force, impulse so far: 10 scalars), keyed by the
    // ids: they travel with the migrants, and the halo gets them too
    const label nRow = 10;
    Map<label> rowOfId(2*nOwn + 1);
    DynamicList<scalar> rows;
    const bool coupled = (fluidVelocity_.size() >= nOwn && nOwn > 0);
    auto appendRow = [&](const label i)
    {
        for (direction c = 0; c < 3; ++c)
        {
            rows.append(fluidVelocity_[i][c]);
        }
        rows.append(fluidDragCoeff_[i]);
        for (direction c = 0; c < 3; ++c)
        {
            rows.append(fluidForce_[i][c]);
        }
        for (direction c = 0; c < 3; ++c)
        {
            rows.append(fluidImpulse_[i][c]);
        }
    };
    if (!initial && coupled)
    {
        for (label i = 0; i < nOwn; ++i)
        {
            rowOfId.insert(id_[i], rows.size()/nRow);
            appendRow(i);
        }
    }

    // The owners now
    boolList keep(size(), false);
    labelList dest(nOwn);
    for (label i = 0; i < nOwn; ++i)
    {
        dest[i] = decomp_->owner(x_[i]);
        keep[i] = (dest[i] == me);
    }

    if (initial)
    {
        // Every processor held every grain: the histories of all of them
        // (a restart: each processor read its own files)
        if (Pstream::parRun())
        {
            List<List<char>> rawP(nProcs), rawW(nProcs);
            rawP[me].setSize(label(oldPairs.size()*sizeof(pairHistory)));
            rawW[me].setSize(label(oldWalls.size()*sizeof(wallEntry)));
            if (oldPairs.size())
            {
                std::copy_n
                (
                    reinterpret_cast<const char*>(oldPairs.cdata()),
                    rawP[me].size(), rawP[me].data()
                );
            }
            if (oldWalls.size())
            {
                std::copy_n
                (
                    reinterpret_cast<const char*>(oldWalls.cdata()),
                    rawW[me].size(), rawW[me].data()
                );
            }
            Pstream::gatherList(rawP);
            Pstream::scatterList(rawP);
            Pstream::gatherList(rawW);
            Pstream::scatterList(rawW);
            oldPairs.clear();
            oldWalls.clear();
            for (label q = 0; q < nProcs; ++q)
            {
                const label np = rawP[q].size()/label(sizeof(pairHistory));
                const label n0 = oldPairs.size();
                oldPairs.setSize(n0 + np);
                std::copy_n
                (
                    rawP[q].cdata(), rawP[q].size(),
                    reinterpret_cast<char*>(oldPairs.data() + n0)
                );
                const label nw = rawW[q].size()/label(sizeof(wallEntry));
                const label w0 = oldWalls.size();
                oldWalls.setSize(w0 + nw);
                std::copy_n
                (
                    rawW[q].cdata(), rawW[q].size(),
                    reinterpret_cast<char*>(oldWalls.data() + w0)
                );
            }
        }
    }
    else if (Pstream::parRun())
    {
        // The migrants, with the histories of their pairs
        List<DynamicList<label>> sel(nProcs);
        Map<label> leaving(64);
        for (label i = 0; i < nOwn; ++i)
        {
            if (dest[i] != me)
            {
                sel[dest[i]].append(i);
                leaving.insert(id_[i], dest[i]);
            }
        }
        List<DynamicList<pairHistory>> selPairs(nProcs);
        List<DynamicList<wallEntry>> selWalls(nProcs);
        if (leaving.size())
        {
            for (const pairHistory& p : oldPairs)
            {
                const auto a = leaving.cfind(p.i);
                const auto b = leaving.cfind(p.j);
                if (a.found())
                {
                    selPairs[*a].append(p);
                }
                if (b.found() && !(a.found() && *a == *b))
                {
                    selPairs[*b].append(p);
                }
            }
            for (const wallEntry& p : oldWalls)
            {
                const auto a = leaving.cfind(p.i);
                if (a.found())
                {
                    selWalls[*a].append(p);
                }
            }
        }

        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < nProcs; ++q)
        {
            if (sel[q].size())
            {
                UOPstream os(q, pBufs);
                packGrains(os, sel[q]);
                writeRaw(os, selPairs[q]);
                writeRaw(os, selWalls[q]);
                List<scalar> selRows(coupled ? nRow*sel[q].size() : 0);
                if (coupled)
                {
                    forAll(sel[q], l)
                    {
                        const label r = rowOfId[id_[sel[q][l]]];
                        for (label c = 0; c < nRow; ++c)
                        {
                            selRows[nRow*l + c] = rows[nRow*r + c];
                        }
                    }
                }
                writeRaw(os, selRows);
            }
        }
        labelList recvSizes;
        pBufs.finishedSends(recvSizes);

        // Keep the grains that stay (the ghosts are sent again)
        compactGrains(keep);
        for (label q = 0; q < nProcs; ++q)
        {
            if (q != me && recvSizes[q] > 0)
            {
                UIPstream is(q, pBufs);
                const label n0 = size();
                const label nNew = unpackGrains(is);
                appendRaw(is, oldPairs);
                appendRaw(is, oldWalls);
                DynamicList<scalar> inRows;
                appendRaw(is, inRows);
                if (inRows.size() == nRow*nNew)
                {
                    for (label l = 0; l < nNew; ++l)
                    {
                        rowOfId.set(id_[n0 + l], rows.size()/nRow);
                        for (label c = 0; c < nRow; ++c)
                        {
                            rows.append(inRows[nRow*l + c]);
                        }
                    }
                }
            }
        }
    }
    if (initial || !Pstream::parRun())
    {
        compactGrains(keep);
    }
    nOwned_ = size();
    sortById();

    // The halo
    const labelList& nbr = decomp_->neighbours();
    List<labelList> sendIdx(nbr.size());
    labelList recvCounts(nbr.size(), 0);
    if (Pstream::parRun())
    {
        PstreamBuffers hBufs(Pstream::commsTypes::nonBlocking);
        const scalar h = decomp_->haloWidth();
        forAll(nbr, k)
        {
            DynamicList<label> s;
            for (label i = 0; i < nOwned_; ++i)
            {
                if (decomp_->slabDistance(x_[i], nbr[k]) < h)
                {
                    s.append(i);
                }
            }
            sendIdx[k].transfer(s);
            UOPstream os(nbr[k], hBufs);
            packGrains(os, sendIdx[k]);
        }
        labelList recvSizes;
        hBufs.finishedSends(recvSizes);
        forAll(nbr, k)
        {
            if (recvSizes[nbr[k]] > 0)
            {
                UIPstream is(nbr[k], hBufs);
                recvCounts[k] = unpackGrains(is);
            }
        }
    }
    decomp_->setHalo(sendIdx, recvCounts);

    // The coupling arrays of the new storage: the owned grains' by their
    // ids (zero at the first build or without coupling), then the
    // ghosts' from their owners
    fluidVelocity_.setSize(size(), Zero);
    fluidVelocity_ = Zero;
    fluidDragCoeff_.setSize(size(), 0);
    fluidDragCoeff_ = 0;
    fluidForce_.setSize(size(), Zero);
    fluidForce_ = Zero;
    fluidImpulse_.setSize(size(), Zero);
    fluidImpulse_ = Zero;
    if (!initial && returnReduce(coupled, orOp<bool>()))
    {
        List<scalar> all(nRow*size(), Zero);
        for (label i = 0; i < nOwned_; ++i)
        {
            const auto iter = rowOfId.cfind(id_[i]);
            if (iter.found())
            {
                for (label c = 0; c < nRow; ++c)
                {
                    all[nRow*i + c] = rows[nRow*(*iter) + c];
                }
            }
        }
        decomp_->forwardRows(nOwned_, nRow, all);
        forAll(fluidVelocity_, i)
        {
            const scalar* r = &all[nRow*i];
            fluidVelocity_[i] = vector(r[0], r[1], r[2]);
            fluidDragCoeff_[i] = r[3];
            fluidForce_[i] = vector(r[4], r[5], r[6]);
            fluidImpulse_[i] = vector(r[7], r[8], r[9]);
        }
    }

    // The lists, the histories carried over by the ids
    neighbourList::sortKeyed(oldPairs, oldWalls);
    pairConstValid_ = false;
    const label nLost = returnReduce
    (
        neighbours_.buildDecomposed
        (
            x_, d_, frozen_, labelList(), walls_, skin_, id_, nOwned_,
            oldPairs, oldWalls
        ),
        sumOp<label>()
    );
    if (nLost)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'haloWidth' " << decomp_->haloWidth() << " in "
            << dict_.name() << ": " << nLost << " intact bonds reach beyond"
            << " the halo (a bond stretched further than the halo width"
            << " from a processor's slab): set a larger haloWidth" << nl
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
