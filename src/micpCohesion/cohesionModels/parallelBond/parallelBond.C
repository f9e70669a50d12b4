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

#include "parallelBond.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModels::parallelBond::parallelBond(const dictionary& dict)
:
    bondingCohesionModel(),
    coeffs_(),
    distribution_()
{
    const dictionary& cd = dict.subDict(typeName + "Coeffs");

    const bool hasLambda = cd.found("radiusMultiplier");
    const bool hasRadius = cd.found("bondRadius");
    if (hasLambda == hasRadius)
    {
        FatalIOErrorInFunction(cd)
            << "Give exactly one of the entries 'radiusMultiplier' (lambda, "
            << "Rb = lambda min(R_i, R_j)) and 'bondRadius' (Rb [m])"
            << exit(FatalIOError);
    }
    coeffs_.radiusMultiplier =
        hasLambda ? cd.getCheck<scalar>("radiusMultiplier", scalarMinMax::ge(VSMALL)) : 0;
    coeffs_.bondRadius =
        hasRadius ? cd.getCheck<scalar>("bondRadius", scalarMinMax::ge(VSMALL)) : 0;

    coeffs_.normalStiffness =
        cd.found("normalStiffness")
      ? cd.getCheck<scalar>("normalStiffness", scalarMinMax::ge(VSMALL))
      : 0;
    coeffs_.stiffnessRatio =
        cd.getCheckOrDefault<scalar>
        (
            "stiffnessRatio", 2.5, scalarMinMax::ge(VSMALL)
        );
    coeffs_.shearStiffness =
        cd.found("shearStiffness")
      ? cd.getCheck<scalar>("shearStiffness", scalarMinMax::ge(VSMALL))
      : 0;
    coeffs_.bondYoungsModulus =
        cd.found("bondYoungsModulus")
      ? cd.getCheck<scalar>("bondYoungsModulus", scalarMinMax::ge(VSMALL))
      : 0;

    coeffs_.tensileStrength =
        cd.getCheck<scalar>("tensileStrength", scalarMinMax::ge(0));
    coeffs_.shearStrength =
        cd.getCheckOrDefault<scalar>
        (
            "shearStrength", coeffs_.tensileStrength, scalarMinMax::ge(0)
        );

    if (cd.found("distribution"))
    {
        distribution_.reset(new bondStrengthDistribution(cd));
    }

    Info<< "cohesionModel parallelBond (Potyondy & Cundall 2004):" << nl
        << "    bond radius        ";
    if (hasRadius)
    {
        Info<< coeffs_.bondRadius << " m (bondRadius)" << nl;
    }
    else
    {
        Info<< coeffs_.radiusMultiplier << " min(R_i, R_j) (radiusMultiplier)"
            << nl;
    }
    Info<< "    normal stiffness   ";
    if (coeffs_.normalStiffness > 0)
    {
        Info<< coeffs_.normalStiffness << " Pa/m (normalStiffness)" << nl;
    }
    else if (coeffs_.bondYoungsModulus > 0)
    {
        Info<< coeffs_.bondYoungsModulus
            << " Pa/(R_i + R_j) (bondYoungsModulus)" << nl;
    }
    else
    {
        Info<< "2 Y*/(R_i + R_j) of the pair (default)" << nl;
    }
    Info<< "    shear stiffness    ";
    if (coeffs_.shearStiffness > 0)
    {
        Info<< coeffs_.shearStiffness << " Pa/m (shearStiffness)" << nl;
    }
    else
    {
        Info<< "kn/" << coeffs_.stiffnessRatio << " (stiffnessRatio)" << nl;
    }
    Info<< "    tensile strength   " << coeffs_.tensileStrength << " Pa" << nl
        << "    shear strength     " << coeffs_.shearStrength << " Pa"
        << (cd.found("shearStrength") ? "" : " (default: tensileStrength)")
        << nl
        << "    strength variation "
        << (distribution_.valid() ? "bondStrengthDistribution" : "none (uniform)")
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cohesionModels::parallelBond::strengthFactor
(
    const label idI,
    const label idJ
) const
{
    return distribution_.valid() ? distribution_->sample(idI, idJ) : 1;
}


void Foam::cohesionModels::parallelBond::makeBond
(
    const contactPairCoefficients& c,
    const contactGeometry& g,
    const label idI,
    const label idJ,
    contactHistory& h
) const
{
    h.bond = contactHistory::bondState::intact;
    h.bondCohesionEnergyDensity = strengthFactor(idI, idJ);
    h.bondNormalForce = 0;
    h.bondShearForce = Zero;
    h.bondTwistingMoment = 0;
    h.bondBendingMoment = Zero;

}


Foam::scalar Foam::cohesionModels::parallelBond::bondFrequencySqr
(
    const contactPairCoefficients& c,
    const contactGeometry& g,
    const scalar invMassI,
    const scalar invMassJ,
    const scalar invInertiaI,
    const scalar invInertiaJ
) const
{
    const section s(coeffs_.bondSection(c, g));
    const scalar cI = g.radiusI - 0.5*g.overlap;
    const scalar cJ = g.radiusJ - 0.5*g.overlap;
    const scalar invM = invMassI + invMassJ;
    const scalar invJ = invInertiaI + invInertiaJ;

    // Normal, shear (at the contact point: translation + rolling of both
    // grains), twisting and bending modes, each on its own
    const scalar wn = s.kn*s.area*invM;
    const scalar ws =
        s.ks*s.area*(invM + cI*cI*invInertiaI + cJ*cJ*invInertiaJ);
    const scalar wt = s.ks*s.J*invJ;
    const scalar wb = s.kn*s.I*invJ;

    return max(max(wn, ws), max(wt, wb));
}


void Foam::cohesionModels::parallelBond::writeContactState
(
    const UList<const contactHistory*>& h,
    Ostream& os
) const
{
    const label n = h.size();
    scalarList Fn(n), Mt(n);
    List<vector> Fs(n), Mb(n);
    forAll(h, s)
    {
        Fn[s] = h[s]->bondNormalForce;
        Fs[s] = h[s]->bondShearForce;
        Mt[s] = h[s]->bondTwistingMoment;
        Mb[s] = h[s]->bondBendingMoment;
    }
    os.writeEntry("normalForce", Fn);
    os.writeEntry("shearForce", Fs);
    os.writeEntry("twistingMoment", Mt);
    os.writeEntry("bendingMoment", Mb);
}


Foam::label Foam::cohesionModels::parallelBond::readContactState
(
    const dictionary& dict,
    const UList<contactHistory*>& h
) const
{
    const scalarList Fn(dict.get<scalarList>("normalForce"));
    const List<vector> Fs(dict.get<List<vector>>("shearForce"));
    const scalarList Mt(dict.get<scalarList>("twistingMoment"));
    const List<vector> Mb(dict.get<List<vector>>("bendingMoment"));
    const label n = h.size();
    if (Fn.size() != n || Fs.size() != n || Mt.size() != n || Mb.size() != n)
    {
        FatalIOErrorInFunction(dict)
            << "Inconsistent list sizes in " << dict.name()
            << exit(FatalIOError);
    }
    label nSet = 0;
    forAll(h, s)
    {
        if (h[s])
        {
            h[s]->bondNormalForce = Fn[s];
            h[s]->bondShearForce = Fs[s];
            h[s]->bondTwistingMoment = Mt[s];
            h[s]->bondBendingMoment = Mb[s];
            ++nSet;
        }
    }
    return nSet;
}


// ************************************************************************* //
