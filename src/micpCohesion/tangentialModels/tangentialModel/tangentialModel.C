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

#include "tangentialModel.H"
#include "selectModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(tangentialModel, 0);
    defineRunTimeSelectionTable(tangentialModel, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::tangentialModel> Foam::tangentialModel::New
(
    const dictionary& dict
)
{
    const word modelType
    (
        dict.getOrDefault<word>("tangentialModel", "history")
    );
    const dictionaryConstructorPtr cstr =
        selectModel<tangentialModel>(dict, "tangentialModel", modelType);

    Info<< "    tangentialModel " << modelType
        << (dict.found("tangentialModel") ? "" : " (default)") << nl;

    return autoPtr<tangentialModel>(cstr(dict));
}


// ************************************************************************* //
