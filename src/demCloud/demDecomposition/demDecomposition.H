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

Class
    Foam::demDecomposition

Group
    grpDemCloud

Description
    The geometric decomposition of a decomposed demCloud (demCloudProperties
    'decomposition decomposed;', parallel runs): slabs along one axis,
    processor k owning the grains whose centre lies in its slab, the ghost
    grains (halo) each processor receives from its neighbours, and the
    exchange of the ghosts' positions, velocities and angular velocities
    at every DEM step, with each processor's list-rebuild flag (raw
    non-blocking messages between neighbours only; a bool reduce as well
    if some processors are not neighbours).

    The slabs follow the mesh decomposition: with a mesh, processor k's
    slab is the range of its local mesh points along the axis, the plane
    between two consecutive processors the middle of the gap between
    their ranges (the processor boundary of decomposePar's 'simple'
    method, a plane for a block mesh); the first and last slabs extend to
    infinity, and a slab spans the other two directions whole, so the
    grains outside the mesh (the specimen tube below the EFA channel) are
    assigned by the same planes extended. FatalIOError if two processors'
    ranges overlap by more than 1e-6 of the span (a decomposition that is
    not slabs along the axis: use decomposePar's simple method, (N 1 1)
    for x). Without a mesh (DEM only) the planes split the initial grains
    into slabs of equal counts.

    The halo: grain g owned by processor p is a ghost on processor q if
    the distance of its centre from q's slab is below the halo width
    h >= d_max + skin. At a list build every owned grain lies in its
    slab, and every partner of its pairs (closer than R_i + R_j + skin
    <= d_max + skin) is then within h of that slab: a processor holds
    every partner of its grains until the next build. Neighbours:
    processors whose slabs are closer than h.

Usage
    constant/demCloudProperties:
    \verbatim
    decomposition           decomposed;   // replicated (default)
    decompositionDirection  x;            // x (default), y or z
    haloWidth               1e-3;         // optional, >= d_max + skin
    \endverbatim

SourceFiles
    demDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef demDecomposition_H
#define demDecomposition_H

#include "dictionary.H"
#include "pointField.H"
#include "labelList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

/*---------------------------------------------------------------------------*\
                      Class demDecomposition Declaration
\*---------------------------------------------------------------------------*/

class demDecomposition
{
    // Private Data

        //- The axis of the slabs (0, 1, 2)
        direction axis_;

        //- Lower and upper bounds of each processor's slab along the axis
        scalarList lower_;
        scalarList upper_;

        //- Halo width [m]
        scalar haloWidth_;

        //- The neighbour processors (slabs closer than the halo width),
        //  ascending
        labelList neighbours_;

        //- Is every other processor a neighbour?
        bool allNeighbours_;

        //- Per neighbour: the owned grains sent as its ghosts (storage
        //  indices, ascending) and the number of its grains that are
        //  ghosts here (stored in neighbour order after the owned grains)
        List<labelList> sendIndices_;
        labelList recvCounts_;

        //- Buffers of the per-step exchange
        List<List<scalar>> sendBuf_;
        List<List<scalar>> recvBuf_;


public:

    // Constructors

        //- Construct from the cloud's settings, the mesh (may be null), the
        //  positions of all grains (every processor holds all of them at
        //  the start) and the halo width
        demDecomposition
        (
            const dictionary& dict,
            const polyMesh* meshPtr,
            const UList<vector>& allPositions,
            const scalar haloWidth
        );


    // Member Functions

        //- The processor owning a grain centred at p
        label owner(const point& p) const;

        //- Distance of p from processor k's slab (0 inside)
        scalar slabDistance(const point& p, const label k) const;

        //- The halo width [m]
        scalar haloWidth() const { return haloWidth_; }

        //- The neighbour processors
        const labelList& neighbours() const { return neighbours_; }

        //- Set the halo lists of a build (sendIndices: per neighbour)
        void setHalo
        (
            const List<labelList>& sendIndices,
            const labelList& recvCounts
        );

        //- Number of ghosts
        label nGhosts() const;

        //- After a compaction of the storage (oldToNew, -1: removed; the
        //  ghosts removed are those their owner removed, by the same
        //  criterion): renumber the send lists, count the ghosts left
        void compact(const labelUList& oldToNew, const label nOwnedOld);

        //- The step's exchange with the neighbours: this processor's
        //  rebuild flag and the ghosts' positions, velocities and angular
        //  velocities (ghosts from index nOwned on). Returns whether any
        //  processor needs a list build (the flags of the neighbours: all
        //  processors if every one is a neighbour, as with 2; else one
        //  bool reduce more); then the ghosts are not updated (the build
        //  sends them)
        bool refresh
        (
            const label nOwned,
            UList<vector>& x,
            UList<vector>& v,
            UList<vector>& omega,
            const bool rebuild
        );

        //- Describe the slabs (log)
        void report(Ostream& os) const;

        //- The owned grains each neighbour holds as ghosts (neighbour order)
        const List<labelList>& sendIndices() const { return sendIndices_; }

        //- Rows of w scalars per grain (owned then ghosts): the owned
        //  grains' rows overwrite their ghosts' rows on the neighbours
        //  (collective; neighbours only)
        void forwardRows
        (
            const label nOwned,
            const label w,
            UList<scalar>& rows
        ) const;

        //- Rows of w scalars per grain: each ghost's row goes back to its
        //  owner; received[k] holds neighbour k's rows, aligned with
        //  sendIndices()[k] (collective; neighbours only)
        void reverseRows
        (
            const label nOwned,
            const label w,
            const UList<scalar>& rows,
            List<List<scalar>>& received
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
