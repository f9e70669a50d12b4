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
    Foam::neighbourList

Group
    grpDemCloud

Description
    The grain-grain and grain-wall neighbour lists of demCloud, with their
    contact history: linked cells and a Verlet skin.

    Build: a uniform grid of cells of size d_max + skin over the grains'
    bounding box (enlarged by 1.25 until it has at most 8 n + 64 cells,
    which bounds the memory of a sparse cloud); the pair list holds every
    pair closer than R_i + R_j + skin, except pairs of two frozen grains
    neither of which has a prescribed motion; the wall list every (grain,
    wall element) within R_i + skin of a non-frozen grain (the triangles
    of patch walls binned in a grid, findWallPairs). The lists are
    ordered by (i, j) (ids increase along the storage), so the contact
    history is carried over a rebuild by a linear merge, and the order of
    the force summation does not depend on when the list was built (a
    restart reproduces an uninterrupted run bitwise). An intact bond stays
    in the list whatever the distance (a parallel bond holds across a gap).

    Rebuild (needRebuild): when a grain has moved, or a wall travelled,
    more than skin/2 since the last build, or after invalidate(). The
    grains' test |x - x0|^2 > (skin/2)^2 (as magSqr sums it) four grains at
    a time where the processor has AVX2 (the same decision:
    tests/demCloud/neighbourList/needRebuildTest.C).

    The pair list's history is split (issue 17: the list is streamed at
    every step): a list entry (pairEntry, 40 bytes) holds the members the
    contact loop reads at every step, the shear spring and the bond state,
    and the index of its cold entry (coldHistory: the rolling torque, the
    bond's energy density, forces and moments, 96 bytes) in a separate
    store, or -1 when those members are all +0 (the defaults, compared bit
    for bit, so that a -0 keeps its entry). history(p) gives the whole
    contactHistory, setHistory(p, h) stores it (making a cold entry when
    needed); the cold entries travel with their pairs (their index) at a
    rebuild, a reorder and a compaction, and are stored again in the
    list's order after a build (compactCold: the all-+0 ones dropped); the
    exchange form with the whole history (pairHistory) carries them through
    the decomposed cloud's keyed lists and migration.

SourceFiles
    neighbourList.C
    neighbourListI.H

\*---------------------------------------------------------------------------*/

#ifndef neighbourList_H
#define neighbourList_H

#include "DynamicList.H"
#include "vectorField.H"
#include "scalarList.H"
#include "contactHistory.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demWalls;

/*---------------------------------------------------------------------------*\
                        Class neighbourList Declaration
\*---------------------------------------------------------------------------*/

class neighbourList
{
public:

    // Public Data Types

        //- A grain pair of the list with the part of its contact history
        //  the contact loop reads at every step (the shear spring, the
        //  bond state: 40 bytes); the rest of the history (rolling torque,
        //  bond energy density, parallel-bond forces and moments) in the
        //  list's cold store, cold its index there, -1: all those members
        //  are +0 (contactHistory's defaults, bit for bit)
        struct pairEntry
        {
            label i;
            label j;
            vector shearDisplacement{Zero};
            contactHistory::bondState bond{contactHistory::bondState::none};
            label cold{-1};
        };

        //- The members of contactHistory that are not in pairEntry
        struct coldHistory
        {
            vector rollingTorque;
            scalar bondCohesionEnergyDensity;
            vector bondShearForce;
            vector bondBendingMoment;
            scalar bondNormalForce;
            scalar bondTwistingMoment;
        };

        //- A grain pair with its whole history: the lists' exchange form
        //  (keyedLists, sortKeyed, buildDecomposed's old pairs, the
        //  decomposed cloud's migration)
        struct pairHistory
        {
            label i;
            label j;
            contactHistory history;
        };

        //- A grain-wall element pair with its history
        struct wallEntry
        {
            label i;
            label w;
            contactHistory history;
        };


private:

    // Private Data

        //- The grain pairs, ordered by (i, j)
        DynamicList<pairEntry> pairs_;

        //- The cold part of the pairs' histories (pairEntry::cold)
        DynamicList<coldHistory> cold_;

        //- The grain-wall pairs, ordered by (i, w)
        DynamicList<wallEntry> wallPairs_;

        //- Grain positions at the last build
        vectorField x0_;

        //- Wall travels at the last build
        scalarList wallTravel0_;

        //- Are the lists valid?
        bool valid_;

        //- Builds so far
        label nRebuilds_;

        //- Linked cells: first grain of each cell, next grain of a grain
        labelList cellHead_;
        labelList cellNext_;


    // Private Member Functions

        //- Is the cold part of h all +0 (bit for bit: -0 is not)?
        static inline bool coldIsZero(const contactHistory& h);

        //- The cold part of h
        static inline coldHistory coldOf(const contactHistory& h);

        //- The cold store in the list's order, one entry per pair that
        //  has one that is not all +0 (after a build or compaction)
        void compactCold();

        //- The grain pairs closer than R_i + R_j + skin (linked cells), for
        //  each grain i in storage order its partners j in ascending
        //  order: of the storage index (key empty: j > i) or of key
        //  (key[j] > key[i]; pairs of two grains at or beyond nOwned, two
        //  ghosts, skipped)
        void findPairs
        (
            const UList<vector>& x,
            const UList<scalar>& d,
            const UList<bool>& frozen,
            const labelUList& moving,
            const scalar skin,
            const labelUList& key,
            const label nOwned,
            DynamicList<pairEntry>& newPairs
        );

        //- The wall elements within R_i + skin of each grain i < nGrains
        //  that is not frozen, for each grain in storage order its
        //  elements in ascending order (the serial build: all grains; the
        //  decomposed build: the owned ones). From 64 triangles on, the
        //  triangles are binned in a grid over the grains (each in the
        //  cells its box enlarged by the largest reach meets) and a grain
        //  tests its cell's triangles and the analytic elements only: the
        //  same list as testing every element
        static void findWallPairs
        (
            const UList<vector>& x,
            const UList<scalar>& d,
            const UList<bool>& frozen,
            const demWalls& walls,
            const scalar skin,
            const label nGrains,
            DynamicList<wallEntry>& newWalls
        );


public:

    // Constructors

        //- Construct empty (invalid)
        neighbourList();


    // Member Functions

        //- The grain pairs
        DynamicList<pairEntry>& pairs() { return pairs_; }
        const DynamicList<pairEntry>& pairs() const { return pairs_; }

        //- The whole history of a pair of the list
        inline contactHistory history(const pairEntry& p) const;

        //- Set the whole history of a pair of the list (a cold entry made
        //  when the cold part is not all +0 and the pair has none)
        inline void setHistory(pairEntry& p, const contactHistory& h);

        //- Forget a pair's springs (contactHistory::resetSprings)
        inline void resetSprings(pairEntry& p);

        //- The number of cold entries
        label nCold() const { return cold_.size(); }

        //- The grain-wall pairs
        DynamicList<wallEntry>& wallPairs() { return wallPairs_; }
        const DynamicList<wallEntry>& wallPairs() const { return wallPairs_; }

        //- Builds so far
        label nRebuilds() const { return nRebuilds_; }

        //- Are the lists valid?
        bool valid() const { return valid_; }

        //- Mark the lists for a rebuild
        void invalidate() { valid_ = false; }

        //- Rebuild the lists, carrying the history over (moving: the
        //  grains with a prescribed motion)
        void build
        (
            const UList<vector>& x,
            const UList<scalar>& d,
            const UList<bool>& frozen,
            const labelUList& moving,
            const demWalls& walls,
            const scalar skin
        );

        //- The decomposed cloud's build (demCloud, decomposition
        //  decomposed): the grains [0, nOwned) owned, the others ghosts;
        //  the pairs with an owned grain, the wall pairs of the owned
        //  grains, ordered by the keys (the ids: the order of the serial
        //  list, so that a grain's force is summed in the serial order);
        //  the history carried over from oldPairs, oldWalls (keyed by the
        //  ids, sorted and unique: sortKeyed). Returns the number of
        //  intact bonds of an owned grain whose partner is not here (0
        //  unless a bond stretched beyond the halo)
        label buildDecomposed
        (
            const UList<vector>& x,
            const UList<scalar>& d,
            const UList<bool>& frozen,
            const labelUList& moving,
            const demWalls& walls,
            const scalar skin,
            const labelUList& key,
            const label nOwned,
            const UList<pairHistory>& oldPairs,
            const UList<wallEntry>& oldWalls
        );

        //- The lists with the storage indices replaced by key (the ids)
        void keyedLists
        (
            const labelUList& key,
            DynamicList<pairHistory>& pairs,
            DynamicList<wallEntry>& walls
        ) const;

        //- Sort keyed lists by key, one entry per key
        static void sortKeyed
        (
            DynamicList<pairHistory>& pairs,
            DynamicList<wallEntry>& walls
        );

        //- Has a grain moved (or a wall travelled) more than skin/2
        //  since the last build, or are the lists invalid?
        bool needRebuild
        (
            const UList<vector>& x,
            const demWalls& walls,
            const scalar skin
        ) const;

        //- After a reordering of the storage (grain i is now oldToNew[i],
        //  a permutation; demCloud grainOrder): the lists renumbered and
        //  sorted again by (i, j) and (i, w); a pair whose grains now come
        //  in the other order is turned round with its history
        //  (contactHistory on i becomes the one on j: flipHistory); the
        //  positions of the last build follow their grains
        void permute(const labelUList& oldToNew);

        //- The history of pair (i, j) as the history of (j, i): the
        //  vectors on i (shear displacement, rolling torque, bond shear
        //  force and bending moment) change sign; the scalars along e_n
        //  (bond normal force, twisting moment), the cohesion energy
        //  density and the bond state are the pair's
        static void flipHistory(contactHistory& h);

        //- The same of a pair of the list (a pair without a cold entry
        //  gets one: its zero vectors become -0, as flipHistory's)
        void flipHistory(pairEntry& p);

        //- After the storage's compaction from n grains: drop the pairs
        //  of removed grains, renumber the others (oldToNew, -1: removed;
        //  monotone, so the order is kept)
        void compact(const labelUList& oldToNew, const label nNew);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "neighbourListI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
