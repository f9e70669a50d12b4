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
    Foam::contactModel

Group
    grpMicpCohesion

Description
    Base class of the normal + tangential contact laws (run-time selectable,
    entry 'contactModel'). The selection happens once per cloud; the
    derived class then hands out a small non-virtual kernel (its nested
    'kernel' struct) that the contact loop calls inline, through
    contactLaw::visit (see contactLaw.H).

    Every model shares the history tangential spring of LIGGGHTS
    'tangential history' (tangentialHistory.H).

Usage
    \verbatim
    contactModel    hertzMindlin;   // or linearSpringDashpot
    \endverbatim

SourceFiles
    contactModel.C
    contactModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "MinMax.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contactPairCoefficients.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                        Class contactModel Declaration
\*---------------------------------------------------------------------------*/

class contactModel
{
protected:

    // Protected Data

        //- The model's coefficients: the <typeName>Coeffs sub-dictionary
        //  (empty if absent)
        const dictionary coeffDict_;


public:

    // Public Data Types

        //- The concrete models, for the switch-once kernel dispatch
        enum class modelKind
        {
            hertzMindlin,
            linearSpringDashpot
        };


    //- Runtime type information
    TypeName("contactModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            contactModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the contact law dictionary and the model's name
        contactModel(const dictionary& dict, const word& modelName);

        //- No copy construct
        contactModel(const contactModel&) = delete;

        //- No copy assignment
        void operator=(const contactModel&) = delete;


    // Selectors

        //- Select from the entry 'contactModel' of dict
        static autoPtr<contactModel> New(const dictionary& dict);


    //- Destructor
    virtual ~contactModel() = default;


    // Member Functions

        //- Which concrete model this is
        virtual modelKind kind() const = 0;

        //- Fill in the model's own per-pair coefficients (once)
        virtual void setCoefficients(contactPairCoefficients&) const
        {}

        //- The model's coefficients dictionary
        const dictionary& coeffDict() const
        {
            return coeffDict_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
