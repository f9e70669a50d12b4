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

#include "timeStepCheck.H"
#include "contactLaw.H"
#include "contactGeometry.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::timeStepCheck::timeStepCheck(const scalar characteristicVelocity)
:
    characteristicVelocity_(characteristicVelocity),
    checked_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::timeStepCheck::check
(
    const word& cloudName,
    const dictionary& dict,
    const contactLaw& law,
    const demGrains& grains,
    const UList<neighbourList::pairEntry>& pairs,
    const scalar deltaT
) const
{
    typedef neighbourList::pairEntry pairEntry;
    const UList<vector>& x = grains.x_;
    const UList<vector>& v = grains.v_;
    const UList<vector>& omega = grains.omega_;
    const UList<scalar>& d = grains.d_;
    const UList<scalar>& rho = grains.rho_;
    const UList<scalar>& mass = grains.mass_;
    const UList<scalar>& invMass = grains.invMass_;
    const UList<scalar>& invInertia = grains.invInertia_;
    const UList<label>& material = grains.material_;
    const UList<label>& origId = grains.origId_;
    const UList<bool>& frozen = grains.frozen_;
    const label nGrains = grains.size();

    checked_ = true;
    if (nGrains == 0)
    {
        return;
    }

    const dictionary& matDict = dict.subDict("materials");
    const wordList& names = law.materials().names();

    scalar minRayleigh = VGREAT;
    scalar maxHertzFraction = 0;
    label worst = -1;
    forAll(x, i)
    {
        const dictionary& md = matDict.subDict(names[material[i]]);
        const scalar Y = md.get<scalar>("youngsModulus");
        const scalar nu = md.get<scalar>("poissonsRatio");
        const scalar G = Y/(2*(1 + nu));
        const scalar R = 0.5*d[i];
        // Rayleigh time (physics-references.md; LIGGGHTS check/timestep/gran)
        const scalar TR =
            constant::mathematical::pi*R*sqrt(rho[i]/G)/(0.1631*nu + 0.8766);
        if (TR < minRayleigh)
        {
            minRayleigh = TR;
            worst = i;
        }
        // Hertz contact time of two equal grains at the characteristic
        // impact speed (Johnson 1985)
        const scalar Es =
            law.materials().pair(material[i], material[i]).effectiveYoungsModulus;
        const scalar ms = 0.5*mass[i];
        const scalar Rs = 0.5*R;
        const scalar tc =
            2.8683*pow(sqr(ms)/(Rs*sqr(Es)*characteristicVelocity_), 0.2);
        maxHertzFraction = max(maxHertzFraction, deltaT/tc);
    }

    Info<< "demCloud " << cloudName << ": time step " << deltaT
        << " s = " << deltaT/minRayleigh << " of the Rayleigh time "
        << minRayleigh << " s (grain " << origId[worst] << "), "
        << "1/" << 1/maxHertzFraction << " of the Hertz contact time at "
        << characteristicVelocity_ << " m/s" << endl;

    const bool force = dict.getOrDefault<bool>("forceTimeStep", false);
    if (deltaT > minRayleigh && !force)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'timeStep' " << deltaT << " s exceeds the Rayleigh "
            << "time step " << minRayleigh << " s of the grains (diameter "
            << d[worst] << " m, material " << names[material[worst]]
            << "); use a step below " << 0.2*minRayleigh
            << " s or set 'forceTimeStep true'"
            << exit(FatalIOError);
    }
    if (deltaT > 0.2*minRayleigh)
    {
        WarningInFunction
            << "Entry 'timeStep' " << deltaT << " s is above 20 % of the "
            << "Rayleigh time step " << minRayleigh << " s" << endl;
    }
    if (maxHertzFraction > 0.05)
    {
        WarningInFunction
            << "Entry 'timeStep' resolves the Hertz contact time with only "
            << 1/maxHertzFraction << " steps (fewer than 20)" << endl;
    }

    // Bonds (parallelBond): per grain the sum of the squared angular
    // frequencies of its bonds, an estimate of its highest frequency
    // (exact for one bond to a fixed grain); velocity Verlet is stable
    // for omega dt < 2
    scalarField omega2(nGrains, 0);
    label nBonded = 0;
    for (const pairEntry& p : pairs)
    {
        if (p.bond != contactHistory::bondState::intact)
        {
            continue;
        }
        const label i = p.i;
        const label j = p.j;
        const contactGeometry g
        (
            contactGeometry::particleParticle
            (
                x[i], x[j], 0.5*d[i], 0.5*d[j], v[i], v[j],
                omega[i], omega[j], mass[i], mass[j]
            )
        );
        const scalar w2 =
            law.cohesion().bondFrequencySqr
            (
                law.materials().pair(material[i], material[j]),
                g,
                frozen[i] ? 0 : invMass[i],
                frozen[j] ? 0 : invMass[j],
                frozen[i] ? 0 : invInertia[i],
                frozen[j] ? 0 : invInertia[j]
            );
        if (w2 > 0)
        {
            omega2[i] += w2;
            omega2[j] += w2;
            ++nBonded;
        }
    }
    if (nBonded)
    {
        const scalar wMax = sqrt(max(omega2));
        const scalar dtStable = 2/wMax;
        Info<< "demCloud " << cloudName << ": " << nBonded << " bonds, highest "
            << "bond frequency " << wMax << " rad/s: time step " << deltaT
            << " s = " << deltaT/dtStable << " of the stability limit "
            << dtStable << " s, " << constant::mathematical::twoPi/wMax/deltaT
            << " steps per bond period" << endl;
        if (deltaT > dtStable && !force)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'timeStep' " << deltaT << " s exceeds the "
                << "stability limit 2/omega = " << dtStable << " s of the "
                << "bonds (parallelBondCoeffs); use a step below "
                << 0.1*dtStable << " s, softer bonds, or set "
                << "'forceTimeStep true'"
                << exit(FatalIOError);
        }
        if (constant::mathematical::twoPi/wMax < 20*deltaT)
        {
            WarningInFunction
                << "Entry 'timeStep' resolves the bond period with fewer "
                << "than 20 steps" << endl;
        }
    }

}


// ************************************************************************* //
