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

#include "demDecomposition.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "SubList.H"
#include "polyMesh.H"
#include "Pstream.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "ListOps.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demDecomposition::demDecomposition
(
    const dictionary& dict,
    const polyMesh* meshPtr,
    const UList<vector>& allPositions,
    const scalar haloWidth
)
:
    axis_(0),
    lower_(Pstream::nProcs(), -VGREAT),
    upper_(Pstream::nProcs(), VGREAT),
    haloWidth_(haloWidth),
    neighbours_(),
    allNeighbours_(true),
    sendIndices_(),
    recvCounts_(),
    sendBuf_(),
    recvBuf_()
{
    const word dirName
    (
        dict.getOrDefault<word>("decompositionDirection", "x")
    );
    if (dirName == "x" || dirName == "y" || dirName == "z")
    {
        axis_ = direction(dirName[0] - 'x');
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'decompositionDirection' " << dirName << " in "
            << dict.name() << ": expected x, y or z" << nl
            << exit(FatalIOError);
    }

    const label nProcs = Pstream::nProcs();
    // The planes between consecutive slabs, the slabs in order along the
    // axis (slabProc: the processor of each slab)
    labelList slabProc(identity(nProcs));
    scalarList planes(max(nProcs - 1, label(0)), scalar(0));

    if (meshPtr)
    {
        // This processor's range of mesh points along the axis (local:
        // polyMesh::bounds() is reduced over the processors)
        scalar lo = VGREAT, hi = -VGREAT;
        for (const point& p : meshPtr->points())
        {
            lo = min(lo, p[axis_]);
            hi = max(hi, p[axis_]);
        }
        List<scalar> los(nProcs), his(nProcs);
        los[Pstream::myProcNo()] = lo;
        his[Pstream::myProcNo()] = hi;
        Pstream::gatherList(los);
        Pstream::scatterList(los);
        Pstream::gatherList(his);
        Pstream::scatterList(his);
        sortedOrder(los, slabProc);
        const scalar span = max(his) - min(los);
        for (label k = 0; k + 1 < nProcs; ++k)
        {
            const label a = slabProc[k];
            const label b = slabProc[k + 1];
            if (his[a] > los[b] + 1e-6*span)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'decomposition decomposed' in " << dict.name()
                    << ": the mesh of processor " << a << " spans ["
                    << los[a] << ", " << his[a] << "] along "
                    << dirName << ", that of processor " << b << " ["
                    << los[b] << ", " << his[b] << "]: the mesh "
                    << "decomposition is not slabs along "
                    << dirName << " (decomposePar method simple, n (N 1 1) "
                    << "for x; or set 'decompositionDirection')" << nl
                    << exit(FatalIOError);
            }
            planes[k] = 0.5*(his[a] + los[b]);
        }
    }
    else if (nProcs > 1)
    {
        // Equal counts of the initial grains
        List<scalar> c(allPositions.size());
        forAll(c, i)
        {
            c[i] = allPositions[i][axis_];
        }
        std::sort(c.begin(), c.end());
        const label n = c.size();
        for (label k = 0; k + 1 < nProcs; ++k)
        {
            const label m = ((k + 1)*n)/nProcs;
            planes[k] =
                n == 0 ? 0
              : m <= 0 ? c[0]
              : m >= n ? c[n - 1]
              : 0.5*(c[m - 1] + c[m]);
        }
    }

    forAll(slabProc, k)
    {
        const label p = slabProc[k];
        lower_[p] = (k == 0 ? -VGREAT : planes[k - 1]);
        upper_[p] = (k + 1 == nProcs ? VGREAT : planes[k]);
    }

    // The neighbours: slabs closer than the halo width
    DynamicList<label> nbr;
    const label me = Pstream::myProcNo();
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me)
        {
            continue;
        }
        const scalar gap = max(lower_[q] - upper_[me], lower_[me] - upper_[q]);
        if (gap < haloWidth_)
        {
            nbr.append(q);
        }
    }
    neighbours_.transfer(nbr);
    // (every processor must take the same path in refresh)
    allNeighbours_ =
        returnReduce(neighbours_.size() == nProcs - 1, andOp<bool>());
    sendIndices_.setSize(neighbours_.size());
    recvCounts_.setSize(neighbours_.size(), 0);
    sendBuf_.setSize(neighbours_.size());
    recvBuf_.setSize(neighbours_.size());
    setHalo(List<labelList>(sendIndices_), labelList(recvCounts_));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demDecomposition::owner(const point& p) const
{
    const scalar c = p[axis_];
    forAll(lower_, k)
    {
        if (c >= lower_[k] && c < upper_[k])
        {
            return k;
        }
    }
    // NaN or beyond VGREAT: the last slab's processor
    return findMax(upper_);
}


Foam::scalar Foam::demDecomposition::slabDistance
(
    const point& p,
    const label k
) const
{
    const scalar c = p[axis_];
    return max(scalar(0), max(lower_[k] - c, c - upper_[k]));
}


void Foam::demDecomposition::setHalo
(
    const List<labelList>& sendIndices,
    const labelList& recvCounts
)
{
    sendIndices_ = sendIndices;
    recvCounts_ = recvCounts;
    forAll(neighbours_, k)
    {
        // 9 scalars per grain, then the sender's rebuild flag
        sendBuf_[k].setSize(9*sendIndices_[k].size() + 1);
        recvBuf_[k].setSize(9*recvCounts_[k] + 1);
    }
}


Foam::label Foam::demDecomposition::nGhosts() const
{
    label n = 0;
    for (const label c : recvCounts_)
    {
        n += c;
    }
    return n;
}


void Foam::demDecomposition::compact
(
    const labelUList& oldToNew,
    const label nOwnedOld
)
{
    forAll(neighbours_, k)
    {
        labelList& s = sendIndices_[k];
        label m = 0;
        forAll(s, l)
        {
            if (oldToNew[s[l]] >= 0)
            {
                s[m++] = oldToNew[s[l]];
            }
        }
        s.setSize(m);
    }
    label start = nOwnedOld;
    forAll(neighbours_, k)
    {
        label kept = 0;
        for (label l = 0; l < recvCounts_[k]; ++l)
        {
            if (oldToNew[start + l] >= 0)
            {
                ++kept;
            }
        }
        start += recvCounts_[k];
        recvCounts_[k] = kept;
    }
    setHalo(List<labelList>(sendIndices_), labelList(recvCounts_));
}


bool Foam::demDecomposition::refresh
(
    const label nOwned,
    UList<vector>& x,
    UList<vector>& v,
    UList<vector>& omega,
    const bool rebuild
)
{
    if (!Pstream::parRun())
    {
        return rebuild;
    }
    const label startRequest = UPstream::nRequests();
    const int tag = UPstream::msgType() + 17;

    forAll(neighbours_, k)
    {
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking,
            neighbours_[k],
            reinterpret_cast<char*>(recvBuf_[k].data()),
            std::streamsize(recvBuf_[k].size()*sizeof(scalar)),
            tag
        );
    }
    forAll(neighbours_, k)
    {
        const labelList& s = sendIndices_[k];
        scalar* b = sendBuf_[k].data();
        for (const label i : s)
        {
            for (direction c = 0; c < 3; ++c)
            {
                b[c] = x[i][c];
                b[3 + c] = v[i][c];
                b[6 + c] = omega[i][c];
            }
            b += 9;
        }
        *b = rebuild ? 1 : 0;
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking,
            neighbours_[k],
            reinterpret_cast<const char*>(sendBuf_[k].cdata()),
            std::streamsize(sendBuf_[k].size()*sizeof(scalar)),
            tag
        );
    }
    UPstream::waitRequests(startRequest);

    bool any = rebuild;
    forAll(neighbours_, k)
    {
        any = any || (recvBuf_[k].last() != 0);
    }
    if (!allNeighbours_)
    {
        // Some processors are not neighbours: one reduce
        reduce(any, orOp<bool>());
    }
    if (any)
    {
        // The lists are built again (with the halo): the ghosts come then
        return true;
    }

    label g = nOwned;
    forAll(neighbours_, k)
    {
        const scalar* b = recvBuf_[k].cdata();
        for (label l = 0; l < recvCounts_[k]; ++l, ++g, b += 9)
        {
            for (direction c = 0; c < 3; ++c)
            {
                x[g][c] = b[c];
                v[g][c] = b[3 + c];
                omega[g][c] = b[6 + c];
            }
        }
    }
    return false;
}


void Foam::demDecomposition::report(Ostream& os) const
{
    os  << "slabs along " << char('x' + axis_) << ", halo width "
        << haloWidth_ << " m; processor " << Pstream::myProcNo() << ": ["
        << lower_[Pstream::myProcNo()] << ", "
        << upper_[Pstream::myProcNo()] << "), neighbours " << neighbours_;
}


void Foam::demDecomposition::forwardRows
(
    const label nOwned,
    const label w,
    UList<scalar>& rows
) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(neighbours_, k)
    {
        const labelList& s = sendIndices_[k];
        List<scalar> buf(w*s.size());
        forAll(s, l)
        {
            for (label c = 0; c < w; ++c)
            {
                buf[w*l + c] = rows[w*s[l] + c];
            }
        }
        UOPstream os(neighbours_[k], pBufs);
        os << buf;
    }
    pBufs.finishedSends();
    label g = nOwned;
    forAll(neighbours_, k)
    {
        UIPstream is(neighbours_[k], pBufs);
        List<scalar> buf(is);
        if (buf.size() != w*recvCounts_[k])
        {
            FatalErrorInFunction
                << "Processor " << Pstream::myProcNo() << ": "
                << buf.size()/max(w, 1) << " ghost rows from processor "
                << neighbours_[k] << ", expected " << recvCounts_[k]
                << abort(FatalError);
        }
        forAll(buf, l)
        {
            rows[w*g + l] = buf[l];
        }
        g += recvCounts_[k];
    }
}


void Foam::demDecomposition::reverseRows
(
    const label nOwned,
    const label w,
    const UList<scalar>& rows,
    List<List<scalar>>& received
) const
{
    received.setSize(neighbours_.size());
    if (!Pstream::parRun())
    {
        return;
    }
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    label g = nOwned;
    forAll(neighbours_, k)
    {
        const SubList<scalar> ghostRows(rows, w*recvCounts_[k], w*g);
        UOPstream os(neighbours_[k], pBufs);
        os << ghostRows;
        g += recvCounts_[k];
    }
    pBufs.finishedSends();
    forAll(neighbours_, k)
    {
        UIPstream is(neighbours_[k], pBufs);
        is >> received[k];
        if (received[k].size() != w*sendIndices_[k].size())
        {
            FatalErrorInFunction
                << "Processor " << Pstream::myProcNo() << ": "
                << received[k].size()/max(w, 1) << " rows from processor "
                << neighbours_[k] << "'s ghosts, expected "
                << sendIndices_[k].size() << abort(FatalError);
        }
    }
}


// ************************************************************************* //
