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

#include <cstdint>
#include <cstring>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline bool Foam::neighbourList::coldIsZero(const contactHistory& h)
{
    // The members' bits or-ed: 0 only if every one is +0
    const scalar s[12] =
    {
        h.rollingTorque.x(), h.rollingTorque.y(), h.rollingTorque.z(),
        h.bondCohesionEnergyDensity,
        h.bondShearForce.x(), h.bondShearForce.y(), h.bondShearForce.z(),
        h.bondBendingMoment.x(), h.bondBendingMoment.y(),
        h.bondBendingMoment.z(),
        h.bondNormalForce, h.bondTwistingMoment
    };
    std::uint64_t bits = 0;
    for (const scalar v : s)
    {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof(b));
        bits |= b;
    }
    return bits == 0;
}


inline Foam::neighbourList::coldHistory Foam::neighbourList::coldOf
(
    const contactHistory& h
)
{
    return coldHistory
    {
        h.rollingTorque,
        h.bondCohesionEnergyDensity,
        h.bondShearForce,
        h.bondBendingMoment,
        h.bondNormalForce,
        h.bondTwistingMoment
    };
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::contactHistory Foam::neighbourList::history
(
    const pairEntry& p
) const
{
    contactHistory h;
    h.shearDisplacement = p.shearDisplacement;
    h.bond = p.bond;
    if (p.cold >= 0)
    {
        const coldHistory& c = cold_[p.cold];
        h.rollingTorque = c.rollingTorque;
        h.bondCohesionEnergyDensity = c.bondCohesionEnergyDensity;
        h.bondShearForce = c.bondShearForce;
        h.bondBendingMoment = c.bondBendingMoment;
        h.bondNormalForce = c.bondNormalForce;
        h.bondTwistingMoment = c.bondTwistingMoment;
    }
    return h;
}


inline void Foam::neighbourList::setHistory
(
    pairEntry& p,
    const contactHistory& h
)
{
    p.shearDisplacement = h.shearDisplacement;
    p.bond = h.bond;
    if (p.cold >= 0)
    {
        cold_[p.cold] = coldOf(h);
    }
    else if (!coldIsZero(h))
    {
        p.cold = cold_.size();
        cold_.append(coldOf(h));
    }
}


inline void Foam::neighbourList::resetSprings(pairEntry& p)
{
    p.shearDisplacement = Zero;
    if (p.cold >= 0)
    {
        cold_[p.cold].rollingTorque = Zero;
    }
}


// ************************************************************************* //
