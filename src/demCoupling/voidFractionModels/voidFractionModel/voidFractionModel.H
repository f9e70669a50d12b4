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
    Foam::voidFractionModel

Group
    grpDemCoupling

Description
    Base class of the models that share a grain among the CFD cells it
    occupies (run-time selectable, entry 'voidFractionModel' of the
    'coupling' dictionary): the grain's volume for the fluid volume fraction
    alpha, and the same shares for its momentum exchange with the fluid.

    cellShares() gives the cells of this processor that hold part of the
    grain and the fraction of the grain's volume in each. The fractions sum
    to 1 for a grain inside the mesh and to less where part of it lies
    outside (e.g. below the channel bottom, inside the specimen tube, which
    the CFD mesh does not include): that part displaces no fluid.

SourceFiles
    voidFractionModel.C
    voidFractionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModel_H
#define voidFractionModel_H

#include "polyMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "DynamicList.H"
#include "tetPointInCell.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class voidFractionModel Declaration
\*---------------------------------------------------------------------------*/

class voidFractionModel
{
protected:

    // Protected Data

        //- The CFD mesh
        const polyMesh& mesh_;

        //- The bounding box of this processor's part of the mesh (not
        //  polyMesh::bounds(), which is reduced over the processors: with
        //  it every processor tree-searched for the sub-points of every
        //  grain in the domain, and the processor without grains paid
        //  2.7 times the serial search)
        const boundBox localBounds_;

        //- polyMesh::pointInCell with the cells' tets kept (the same
        //  answers; a tenth of the instructions)
        const tetPointInCell pointInCell_;


public:

    //- Runtime type information
    TypeName("voidFractionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            voidFractionModel,
            dictionary,
            (const dictionary& dict, const polyMesh& mesh),
            (dict, mesh)
        );


    // Constructors

        //- Construct from the coupling dictionary and the mesh
        voidFractionModel(const dictionary& dict, const polyMesh& mesh);

        //- No copy construct
        voidFractionModel(const voidFractionModel&) = delete;

        //- No copy assignment
        void operator=(const voidFractionModel&) = delete;


    // Selectors

        //- Select from the entry 'voidFractionModel' of dict
        static autoPtr<voidFractionModel> New
        (
            const dictionary& dict,
            const polyMesh& mesh
        );


    //- Destructor
    virtual ~voidFractionModel() = default;


    // Member Functions

        //- The bounding box of this processor's part of the mesh
        const boundBox& localBounds() const
        {
            return localBounds_;
        }

        //- The cell of this processor holding point p, searching the cell
        //  hint and its neighbours first; -1 if none
        label findCellNear(const point& p, const label hint) const;

        //- Number of the points of a grain that are located (the size of
        //  the pointCells of cellShares)
        virtual label nPoints() const = 0;

        //- The cells (of this processor) holding part of the grain of
        //  centre x and diameter d, and the volume fraction of the grain
        //  in each; centreCell is the cell of x (-1 if not here), hint a
        //  cell near the grain to start the searches from (-1: none).
        //  pointCells (nPoints() entries): in, the cells of the grain's
        //  points at its last location (-1: none), tried first (a grain
        //  moves a small part of a cell per CFD step); out, the cells found
        virtual void cellShares
        (
            const point& x,
            const scalar d,
            const label centreCell,
            const label hint,
            UList<label>& pointCells,
            DynamicList<label>& cells,
            DynamicList<scalar>& fractions
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
