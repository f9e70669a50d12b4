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

Description
    Helpers of the micpCohesion tests: a contact law dictionary with two
    materials (sand, wall) built from a string, sphere masses, and a
    resting contact geometry.

\*---------------------------------------------------------------------------*/

#ifndef testContactLaws_H
#define testContactLaws_H

#include "contactLaw.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"

#include <string>
#include <cmath>

namespace Foam
{
namespace testContactLaws
{

//- Quartz grain density [kg/m^3] (G_s = 2.65)
constexpr scalar rhoSand = 2650;

//- Mass of a sphere of radius R
inline scalar sphereMass(const scalar R, const scalar rho = rhoSand)
{
    return (4.0/3.0)*constant::mathematical::pi*R*R*R*rho;
}

//- A dictionary from a string
inline dictionary makeDict(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}

//- A contact law: sand (Y 5e7, nu 0.25) and wall (Y 2e8, nu 0.3)
inline std::string lawText
(
    const std::string& models,
    const scalar restitution = 0.5,
    const scalar friction = 0.5,
    const scalar rollingFriction = 0.1,
    const scalar chi = 0
)
{
    const std::string e = std::to_string(restitution);
    const std::string mu = std::to_string(friction);
    const std::string mur = std::to_string(rollingFriction);
    const std::string k = std::to_string(chi);

    return
        models
      + " materials {"
        " sand { youngsModulus 5e7; poissonsRatio 0.25; restitution " + e
      + "; friction " + mu + "; rollingFriction " + mur
      + "; cohesionEnergyDensity " + k + "; }"
        " wall { youngsModulus 2e8; poissonsRatio 0.3; restitution " + e
      + "; friction " + mu + "; rollingFriction " + mur
      + "; cohesionEnergyDensity " + k + "; }"
        " }";
}

//- Two spheres at rest with overlap dn along x (i right of j)
inline contactGeometry restingPair
(
    const scalar RI,
    const scalar RJ,
    const scalar dn
)
{
    return contactGeometry::particleParticle
    (
        vector(RI + RJ - dn, 0, 0), Zero, RI, RJ, Zero, Zero, Zero, Zero,
        sphereMass(RI), sphereMass(RJ)
    );
}

//- A sphere at rest on the wall y = 0 with overlap dn
inline contactGeometry restingOnWall(const scalar RI, const scalar dn)
{
    return contactGeometry::particleWall
    (
        vector(0, RI - dn, 0), RI, Zero, Zero, sphereMass(RI),
        Zero, vector(0, 1, 0), Zero
    );
}

//- Overlap of two equal sand spheres of radius R (Y = 5e7, nu = 0.25, as
//  lawText) where the Hertz repulsion balances the SJKR pull of chi, by
//  bisection on (4/3) Y* sqrt(R/2) d^(3/2) = chi pi (R d - d^2/4) (the
//  intersection circle of equal spheres: a^2 = R d - d^2/4), i.e. on
//  g(d) = (4/3) Y* sqrt(R/2) sqrt(d) - chi pi (R - d/4); Y* = 5e7/(2 0.9375)
inline scalar sjkrEquilibriumOverlap(const scalar R, const scalar chi)
{
    const scalar Ystar = 5e7/(2*0.9375);
    auto balance = [&](const scalar d)
    {
        return
            (4.0/3.0)*Ystar*std::sqrt(R/2)*std::sqrt(d)
          - chi*constant::mathematical::pi*(R - d/4);
    };
    scalar lo = 1e-15;
    scalar hi = R;
    for (int i = 0; i < 200; ++i)
    {
        const scalar mid = 0.5*(lo + hi);
        (balance(mid) < 0 ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}

} // End namespace testContactLaws
} // End namespace Foam

#endif

// ************************************************************************* //
