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

Function
    Foam::selectModel

Group
    grpMicpCohesion

Description
    The look-up shared by the New selectors of the project's run-time
    selectable models (contact, cohesion, rolling resistance, fluid force,
    turbulent dispersion, void fraction): finds modelName in the
    'dictionary' constructor table of Base and returns its constructor.

    An unknown name is a FatalIOError that names the entry and the model
    asked for, lists the valid names (as OpenFOAM's FatalIOErrorInLookup
    does), and gives the dictionary (its file and scope) with the line of
    the entry (FatalIOErrorInLookup gives the dictionary's lines):
    \verbatim
    --> FOAM FATAL IO ERROR:
    Unknown cohesionModel type sjrk in entry 'cohesionModel'

    Valid cohesionModel types :
    5(cementedBond none parallelBond sjkr sjkr2)

    file: /case/constant/demCloudProperties at line 40.
    \endverbatim
    A model of a library loaded with 'libs' is in the table like the
    project's own.

    selectNamedModel reads the name from the entry first (with a default
    or required).

Usage
    In a New selector:
    \verbatim
    Foam::autoPtr<Foam::cohesionModel>
    Foam::cohesionModel::New(const dictionary& dict)
    {
        return selectNamedModel<cohesionModel>(dict, "cohesionModel")(dict);
    }
    \endverbatim

SourceFiles
    selectModel.H

\*---------------------------------------------------------------------------*/

#ifndef selectModel_H
#define selectModel_H

#include "dictionary.H"
#include "error.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The constructor of modelName from the run-time table of Base; a
//  FatalIOError naming entryName of dict, and listing the valid names, if
//  there is none
template<class Base>
typename Base::dictionaryConstructorPtr selectModel
(
    const dictionary& dict,
    const word& entryName,
    const word& modelName
)
{
    const typename Base::dictionaryConstructorTable* tablePtr =
        Base::dictionaryConstructorTablePtr_;

    if (tablePtr)
    {
        auto cstrIter = tablePtr->cfind(modelName);
        if (cstrIter.found())
        {
            return cstrIter();
        }
    }

    // The lines of the entry if dict has it (a default name has none)
    const entry* ePtr = dict.findEntry(entryName, keyType::LITERAL);

    FatalIOError
    (
        FUNCTION_NAME,
        __FILE__,
        __LINE__,
        dict.name(),
        ePtr ? ePtr->startLineNumber() : dict.startLineNumber(),
        ePtr ? ePtr->endLineNumber() : dict.endLineNumber()
    )   << "Unknown " << entryName << " type " << modelName
        << " in entry '" << entryName << "'"
        << nl << nl
        << "Valid " << entryName << " types :" << nl
        << (tablePtr ? tablePtr->sortedToc() : wordList()) << nl
        << exit(FatalIOError);

    return nullptr;
}


//- The constructor of the model of Base that the entry entryName of dict
//  names (defaultName if dict has no such entry; the entry is required if
//  defaultName is empty): selectModel of that name
template<class Base>
typename Base::dictionaryConstructorPtr selectNamedModel
(
    const dictionary& dict,
    const word& entryName,
    const word& defaultName = word::null
)
{
    return selectModel<Base>
    (
        dict,
        entryName,
        defaultName.empty()
      ? dict.get<word>(entryName)
      : dict.getOrDefault<word>(entryName, defaultName)
    );
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
