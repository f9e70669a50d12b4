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
    Foam::cohesionModel

Group
    grpMicpCohesion

Description
    Base class of the cohesion models (run-time selectable, entry
    'cohesionModel'): none, sjkr, sjkr2, cementedBond. Selected once per
    cloud; each derived class hands out a non-virtual inline 'kernel'
    whose normalForce() returns the (attractive, <= 0) cohesion part of
    the normal force along e_n, and whose separate() is called when a
    contact opens (d_n <= 0).

Usage
    \verbatim
    cohesionModel   sjkr;   // none | sjkr | sjkr2 | cementedBond
    \endverbatim

SourceFiles
    cohesionModel.C
    cohesionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef cohesionModel_H
#define cohesionModel_H

#include "dictionary.H"
#include "MinMax.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                        Class cohesionModel Declaration
\*---------------------------------------------------------------------------*/

class cohesionModel
{
public:

    // Public Data Types

        //- The concrete models, for the switch-once kernel dispatch
        enum class modelKind
        {
            none,
            sjkr,
            sjkr2,
            cementedBond
        };


    //- Runtime type information
    TypeName("cohesionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            cohesionModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Default construct
        cohesionModel() = default;

        //- No copy construct
        cohesionModel(const cohesionModel&) = delete;

        //- No copy assignment
        void operator=(const cohesionModel&) = delete;


    // Selectors

        //- Select from the entry 'cohesionModel' of dict
        static autoPtr<cohesionModel> New(const dictionary& dict);


    //- Destructor
    virtual ~cohesionModel() = default;


    // Member Functions

        //- Which concrete model this is
        virtual modelKind kind() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
