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

#include "micpCementation.H"
#include "sjkr.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::micpCementation::precipitationPattern>
Foam::micpCementation::precipitationPatternNames
({
    { precipitationPattern::automatic, "auto" },
    { precipitationPattern::grainCoating, "grainCoating" },
    { precipitationPattern::meniscusFilling, "meniscusFilling" },
    { precipitationPattern::flatTorus, "flatTorus" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::micpCementation::calculate()
{
    using constant::mathematical::pi;

    const scalar v = cementVolumeRatio();
    coatingThickness_ = 0;

    switch (pattern_)
    {
        case precipitationPattern::grainCoating:
        {
            // (1 + t/R)^3 = 1 + v for each grain
            const scalar shell = std::cbrt(1 + v) - 1;
            const scalar tI = radiusI_*shell;
            const scalar tJ = radiusJ_*shell;
            coatingThickness_ = tI;

            // Intersection circle of the coated spheres, cores touching
            const scalar A = cohesionModels::sjkr::contactArea
            (
                radiusI_ + tI, radiusJ_ + tJ, radiusI_ + radiusJ_
            );
            bondRadius_ = std::sqrt(A/pi);
            break;
        }

        case precipitationPattern::meniscusFilling:
        {
            // Dvorkin et al. 1994 scheme 1: a/R = 2 (v/(3n))^(1/4)
            const scalar R = 2*effectiveRadius();
            bondRadius_ = 2*R*std::pow(v/(3*coordinationNumber_), 0.25);
            break;
        }

        case precipitationPattern::flatTorus:
        {
            const scalar R = 2*effectiveRadius();
            const scalar Vcontact =
                2*v*(4.0/3.0)*pi*R*R*R/coordinationNumber_;

            auto ringVolume = [R](const scalar a)
            {
                return
                    4*pi
                   *(
                        0.5*R*a*a
                      - (R*R*R - std::pow(R*R - a*a, 1.5))/3
                    );
            };

            if (Vcontact >= ringVolume(R))
            {
                FatalErrorInFunction
                    << "Calcite content " << calciteContent_
                    << " fills more than the gap between the grains"
                    << " out to their radius" << nl
                    << exit(FatalError);
            }

            // Bisection: V(a) increases monotonically on [0, R]
            scalar lo = 0;
            scalar hi = R;
            for (label iter = 0; iter < 200 && hi - lo > 1e-15*R; ++iter)
            {
                const scalar mid = 0.5*(lo + hi);
                if (ringVolume(mid) < Vcontact)
                {
                    lo = mid;
                }
                else
                {
                    hi = mid;
                }
            }
            bondRadius_ = 0.5*(lo + hi);
            break;
        }

        case precipitationPattern::automatic:
        {
            FatalErrorInFunction
                << "Pattern not resolved" << nl << abort(FatalError);
            break;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::micpCementation::micpCementation(const dictionary& dict)
:
    calciteContent_
    (
        dict.getCheck<scalar>("calciteContent", scalarMinMax::zero_one())
    ),
    radiusI_
    (
        0.5*dict.getCheck<scalar>("grainDiameter", scalarMinMax::ge(VSMALL))
    ),
    radiusJ_
    (
        0.5*dict.getCheckOrDefault<scalar>
        (
            "partnerGrainDiameter", 2*radiusI_, scalarMinMax::ge(VSMALL)
        )
    ),
    // Quartz (paper Sec. 2.1 / ASTM C778 Ottawa sand)
    sandSpecificGravity_
    (
        dict.getCheckOrDefault<scalar>
        (
            "sandSpecificGravity", 2.65, scalarMinMax::ge(VSMALL)
        )
    ),
    // Calcite, 2.71 (e.g. Deer, Howie & Zussman)
    calciteSpecificGravity_
    (
        dict.getCheckOrDefault<scalar>
        (
            "calciteSpecificGravity", 2.71, scalarMinMax::ge(VSMALL)
        )
    ),
    pattern_
    (
        precipitationPatternNames.getOrDefault
        (
            "precipitationPattern", dict, precipitationPattern::automatic
        )
    ),
    // Dvorkin & Nur 1996 (Geophysics 61:1363): n = 9 for random packing
    coordinationNumber_
    (
        dict.getCheckOrDefault<scalar>
        (
            "coordinationNumber", 9, scalarMinMax::ge(1)
        )
    ),
    // Paper Sec. 4.1 (Ham et al. 2022)
    tensileStrengthBelow_
    (
        dict.getCheckOrDefault<scalar>
        (
            "tensileStrengthBelowTransition", 35e3, scalarMinMax::ge(0)
        )
    ),
    tensileStrengthAbove_
    (
        dict.getCheckOrDefault<scalar>
        (
            "tensileStrengthAboveTransition", 8e3, scalarMinMax::ge(0)
        )
    ),
    tensileStrengthTransition_
    (
        dict.getCheckOrDefault<scalar>
        (
            "tensileStrengthTransition", 0.17, scalarMinMax::zero_one()
        )
    ),
    coatingThickness_(0),
    bondRadius_(0)
{
    if (pattern_ == precipitationPattern::automatic)
    {
        pattern_ = patternOf(calciteContent_);
    }

    calculate();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::micpCementation::precipitationPattern
Foam::micpCementation::patternOf(const scalar calciteContent)
{
    if (calciteContent < 0.15)
    {
        return precipitationPattern::grainCoating;
    }
    else if (calciteContent < 0.20)
    {
        return precipitationPattern::meniscusFilling;
    }

    return precipitationPattern::flatTorus;
}


Foam::scalar Foam::micpCementation::hertzOverlap
(
    const scalar force,
    const scalar effectiveYoungsModulus,
    const scalar effectiveRadius
)
{
    // F = (4/3) Y* sqrt(R*) d^(3/2)  (Johnson 1985, Eq. 4.22)
    return std::pow
    (
        0.75*force/(effectiveYoungsModulus*std::sqrt(effectiveRadius)),
        2.0/3.0
    );
}


Foam::scalar Foam::micpCementation::sjkrArea
(
    const scalar RI,
    const scalar RJ,
    const scalar overlap
)
{
    if (RJ <= 0)
    {
        return cohesionModels::sjkr::wallContactArea(RI, RI - overlap);
    }

    return cohesionModels::sjkr::contactArea(RI, RJ, RI + RJ - overlap);
}


Foam::scalar Foam::micpCementation::selfConsistentCohesionEnergyDensity
(
    const scalar force,
    const scalar effectiveYoungsModulus,
    const scalar RI,
    const scalar RJ,
    const scalar load
)
{
    const scalar Reff = RJ <= 0 ? RI : RI*RJ/(RI + RJ);
    const scalar dn = hertzOverlap(force + load, effectiveYoungsModulus, Reff);

    return force/sjkrArea(RI, RJ, dn);
}


Foam::scalar Foam::micpCementation::cementVolumeRatio() const
{
    return calciteContent_*sandSpecificGravity_/calciteSpecificGravity_;
}


Foam::scalar Foam::micpCementation::bondArea() const
{
    return constant::mathematical::pi*sqr(bondRadius_);
}


Foam::scalar Foam::micpCementation::tensileStrength() const
{
    return
        calciteContent_ < tensileStrengthTransition_
      ? tensileStrengthBelow_
      : tensileStrengthAbove_;
}


Foam::scalar Foam::micpCementation::maxTensileForce() const
{
    return tensileStrength()*bondArea();
}


// ************************************************************************* //
