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

#include "nearBedForcingModel.H"
#include "selectModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::nearBedForcingModel>
Foam::nearBedForcingModel::New
(
    const dictionary& couplingDict,
    const scalar nu
)
{
    const word modelName
    (
        couplingDict.getOrDefault<word>("nearBedForcing", "none")
    );

    return selectModel<nearBedForcingModel>
    (
        couplingDict,
        "nearBedForcing",
        modelName
    )(couplingDict, nu);
}


Foam::autoPtr<Foam::nearBedForcingModel>
Foam::nearBedForcingModel::New
(
    const dictionary& couplingDict,
    const scalar nu,
    const objectRegistry& runTime
)
{
    autoPtr<nearBedForcingModel> model(New(couplingDict, nu));
    model->attach(runTime);
    return model;
}


// ************************************************************************* //
