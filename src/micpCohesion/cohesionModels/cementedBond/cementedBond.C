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

#include "cementedBond.H"
#include "micpCementation.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::cohesionModels::cementedBond::healedCohesionType>
Foam::cohesionModels::cementedBond::healedCohesionTypeNames
({
    { healedCohesionType::none, "none" },
    { healedCohesionType::sjkr, "sjkr" },
    { healedCohesionType::sjkr2, "sjkr2" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModels::cementedBond::cementedBond(const dictionary& dict)
:
    bondingCohesionModel(),
    meanTensileForce_
    (
        dict.subDict(typeName + "Coeffs").getCheck<scalar>
        (
            "meanTensileForce", scalarMinMax::ge(0)
        )
    ),
    distribution_(dict.subDict(typeName + "Coeffs")),
    healed_
    (
        healedCohesionTypeNames.getOrDefault
        (
            "healedCohesion",
            dict.subDict(typeName + "Coeffs"),
            healedCohesionType::none
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cohesionModels::cementedBond::bondStrength
(
    const label idI,
    const label idJ
) const
{
    return meanTensileForce_*distribution_.sample(idI, idJ);
}


void Foam::cohesionModels::cementedBond::makeBond
(
    const contactPairCoefficients& c,
    const contactGeometry& g,
    const label idI,
    const label idJ,
    contactHistory& h
) const
{
    const scalar Fb = bondStrength(idI, idJ);

    h.bond = contactHistory::bondState::intact;
    h.bondCohesionEnergyDensity =
        Fb > 0
      ? micpCementation::selfConsistentCohesionEnergyDensity
        (
            Fb,
            c.effectiveYoungsModulus,
            g.radiusI,
            g.wall ? scalar(-1) : g.radiusJ
        )
      : 0;

}


// ************************************************************************* //
