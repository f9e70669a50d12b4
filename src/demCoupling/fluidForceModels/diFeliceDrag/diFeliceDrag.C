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

#include "diFeliceDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(diFeliceDrag, 0);
    addToRunTimeSelectionTable(fluidForceModel, diFeliceDrag, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::diFeliceDrag::diFeliceDrag
(
    const dictionary& dict,
    const fluidProperties& fluid
)
:
    fluidForceModel(dict, fluid),
    alphaMin_
    (
        dict.optionalSubDict(typeName + "Coeffs")
       .getCheckOrDefault<scalar>("alphaMin", 0.3, scalarMinMax(SMALL, 1))
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::diFeliceDrag::add
(
    const grain& p,
    const fluidAtGrain& f,
    vector& explicitForce,
    scalar& dragCoeff
) const
{
    const scalar alpha = min(max(f.alpha, alphaMin_), 1.0);
    const scalar magUr = mag(f.U - p.v);
    const scalar Re = p.d*alpha*magUr/fluid_.nu;

    // chi -> 3.7 as Re -> 0 (the exponential vanishes)
    const scalar chi =
        Re > VSMALL
      ? 3.7 - 0.65*std::exp(-0.5*sqr(1.5 - std::log10(Re)))
      : 3.7;

    // C_d |U_r| without the 1/sqrt(Re) singularity
    const scalar CdMagUr =
        sqr(0.63*std::sqrt(magUr) + 4.8*std::sqrt(fluid_.nu/(p.d*alpha)));

    dragCoeff +=
        0.5*CdMagUr*fluid_.rho*0.25*constant::mathematical::pi*sqr(p.d)
       *std::pow(alpha, 2 - chi);
}


// ************************************************************************* //
