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
    const bool given = dict.found("tangentialModel");
    const word modelType
    (
        dict.getOrDefault<word>("tangentialModel", "history")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "tangentialModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    Info<< "    tangentialModel " << modelType
        << (given ? "" : " (default)") << nl;

    return autoPtr<tangentialModel>(cstrIter()(dict));
}


// ************************************************************************* //
