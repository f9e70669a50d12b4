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
    Foam::tetPointInCell

Group
    grpDemCoupling

Description
    The point-in-cell test of polyMesh::pointInCell (cell decomposition
    CELL_TETS, the default) with each tet's four half-space planes kept
    per cell once computed: the same test, with the same floating-point
    operations on the same values, so the same answer bit for bit.

    polyMesh::pointInCell asks every tet (cell centre, tet base point and
    two face points; polyMeshTetDecomposition::findTet) of the cell whether
    it holds the point (tetrahedron::inside: the point at most SMALL
    outside each face's plane, with the face normal divided by its
    magnitude + VSMALL). Building each tet and its four unit normals is
    most of the cost (callgrind, efaErosion: about 4,500 instructions a
    test); here the normals and base points of a cell's tets are built on
    the cell's first test and reused, and the test is four dot products
    a tet.

    Before the tets, a point within the sphere about the cell centre that
    every tet's outer face plane keeps out (radius the smallest distance
    of the centre from those planes, less 1e-6 of it) is in the cell: the
    tets' outer faces close the cell about the centre, so the direction
    of the point from the centre lies in the cone of one tet, whose three
    planes through the centre keep it in within round-off (1e-18 m for
    cells of a centimetre, under tetrahedron::inside's tolerance SMALL =
    1e-15 m), and its outer plane is further than the point; so
    tetrahedron::inside of that tet is true, and polyMesh::pointInCell
    too. (A cell with a tet whose outer plane does not keep the centre
    in has no sphere.)

    A point outside the box of the cell's tets by more than a margin m is
    out: written in the barycentric coordinates b_j of a tet of heights
    h_j, a point further than m beyond the box of width W in one
    direction has some b_j < -m/(3 W) (the coordinates sum to 1, at most
    three are negative), so it is more than h_j m/(3 W) outside face j;
    with m = 12 SMALL W/h_min (h_min the smallest height of the cell's
    tets) that is 4 SMALL, beyond tetrahedron::inside's tolerance and
    round-off (under 1e-15 m for points within metres), for every tet.

    The mesh must not move or change (the coupled solver's mesh is
    static). DebugSwitches tetPointInCell 1 compares every answer with
    polyMesh::pointInCell (FatalError on a difference).

SourceFiles
    tetPointInCell.C

\*---------------------------------------------------------------------------*/

#ifndef tetPointInCell_H
#define tetPointInCell_H

#include "polyMesh.H"
#include "DynamicList.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class tetPointInCell Declaration
\*---------------------------------------------------------------------------*/

class tetPointInCell
{
    // Private Data

        //- One tet's half-space planes, as tetrahedron::inside has them:
        //  the planes of faces a, c and d pass through base point b, that
        //  of face b through point c; n are the unit normals
        struct tetPlanes
        {
            point b;
            point c;
            vector na;
            vector nb;
            vector nc;
            vector nd;
        };

        //- The mesh
        const polyMesh& mesh_;

        //- Per cell, the centre of its inner sphere (the cell centre)
        mutable pointField centre_;

        //- Per cell, the square of its inner sphere's radius (0: none)
        mutable scalarField radiusSqr_;

        //- Per cell, the box of its tets grown by the margin of the
        //  outside test
        mutable List<boundBox> bounds_;

        //- Per cell, the index of its first tet in tets_ (-1: not built)
        mutable labelList start_;

        //- Per cell, the number of its tets
        mutable labelList size_;

        //- The tets of the cells built so far
        mutable DynamicList<tetPlanes> tets_;


    // Private Member Functions

        //- Build the planes of the tets of celli
        void build(const label celli) const;

        //- The test on the kept planes
        bool test(const point& p, const label celli) const;


public:

    //- Runtime type information
    ClassName("tetPointInCell");


    // Constructors

        //- Construct for a mesh (nothing built until the first test)
        explicit tetPointInCell(const polyMesh& mesh);

        //- No copy construct
        tetPointInCell(const tetPointInCell&) = delete;

        //- No copy assignment
        void operator=(const tetPointInCell&) = delete;


    // Member Functions

        //- Is p in cell celli (polyMesh::pointInCell(p, celli))
        bool operator()(const point& p, const label celli) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
