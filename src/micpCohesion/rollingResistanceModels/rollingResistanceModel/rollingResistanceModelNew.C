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

#include "rollingResistanceModel.H"
#include "selectModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::rollingResistanceModel>
Foam::rollingResistanceModel::New(const dictionary& dict)
{
    return selectNamedModel<rollingResistanceModel>
    (
        dict, "rollingResistanceModel", "none"
    )(dict);
}


// ************************************************************************* //
