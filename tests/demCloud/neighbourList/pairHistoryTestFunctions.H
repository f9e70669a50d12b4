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
    Test helpers for the pair list's split history storage: a contact
    history with every member nonzero, a function of the pair's (i, j)
    (exact in binary), in three kinds by (i + j) % 3: bonded (intact, every
    member set), not bonded with a rolling torque and a broken bond's
    zeros, and all default (+0, none: no cold entry); and a bitwise
    comparison of two histories (-0 is not +0).

\*---------------------------------------------------------------------------*/

#ifndef pairHistoryTestFunctions_H
#define pairHistoryTestFunctions_H

#include "contactHistory.H"
#include <cstring>

namespace Foam
{

inline contactHistory pairTestHistory(const label i, const label j)
{
    contactHistory h;
    const scalar a = i, b = j;
    switch ((i + j) % 3)
    {
        case 0:
            h.shearDisplacement = vector(a, b, 0.25);
            h.bond = contactHistory::bondState::intact;
            h.rollingTorque = vector(-a, 0.5, b);
            h.bondCohesionEnergyDensity = 1000 + a;
            h.bondShearForce = vector(0.125, -b, a);
            h.bondBendingMoment = vector(b, a, -0.75);
            h.bondNormalForce = 2 + b;
            h.bondTwistingMoment = -3 - a;
            break;
        case 1:
            h.shearDisplacement = vector(b, -a, 0.5);
            h.bond = contactHistory::bondState::broken;
            h.rollingTorque = vector(a, -b, 0.375);
            break;
        default:
            break;
    }
    return h;
}


//- The same bits in every member?
inline bool sameHistory(const contactHistory& a, const contactHistory& b)
{
    auto same = [](const scalar x, const scalar y)
    {
        return std::memcmp(&x, &y, sizeof(scalar)) == 0;
    };
    auto sameV = [&](const vector& x, const vector& y)
    {
        return same(x.x(), y.x()) && same(x.y(), y.y()) && same(x.z(), y.z());
    };
    return
        a.bond == b.bond
     && sameV(a.shearDisplacement, b.shearDisplacement)
     && sameV(a.rollingTorque, b.rollingTorque)
     && same(a.bondCohesionEnergyDensity, b.bondCohesionEnergyDensity)
     && sameV(a.bondShearForce, b.bondShearForce)
     && sameV(a.bondBendingMoment, b.bondBendingMoment)
     && same(a.bondNormalForce, b.bondNormalForce)
     && same(a.bondTwistingMoment, b.bondTwistingMoment);
}

} // End namespace Foam

#endif

// ************************************************************************* //
