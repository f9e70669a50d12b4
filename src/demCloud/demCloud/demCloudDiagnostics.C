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
    demCloud's diagnostics: bonds, coordination number, kinetic energy.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demCloud::nBonds() const
{
    // A pair counted on the processor of its lower-id grain (decomposed)
    const label nOwn = nOwned();
    label n = 0;
    for (const pairEntry& p : pairs_)
    {
        if (p.bond == contactHistory::bondState::intact && p.i < nOwn)
        {
            ++n;
        }
    }
    return n;
}



Foam::scalar Foam::demCloud::coordinationNumber(const bool withWalls) const
{
    // This processor's grains (a decomposed cloud: the owned ones, each
    // contact counted for its owned grains)
    const label n = nOwned();
    if (n == 0)
    {
        return 0;
    }
    label nc = 0;
    for (const pairEntry& p : pairs_)
    {
        const scalar r = mag(x_[p.i] - x_[p.j]);
        if (r < 0.5*(d_[p.i] + d_[p.j]))
        {
            nc += label(p.i < n) + label(p.j < n);
        }
    }
    if (withWalls)
    {
        const UList<demWalls::element>& elems = walls_.elements();
        for (const wallEntry& p : wallPairs_)
        {
            vector wp, wn;
            bool interior;
            if
            (
                walls_.near
                (
                    elems[p.w], x_[p.i], 0.5*d_[p.i], wp, wn, interior
                )
            )
            {
                ++nc;
            }
        }
    }
    return scalar(nc)/n;
}


Foam::scalar Foam::demCloud::kineticEnergy() const
{
    // This processor's grains (a decomposed cloud: the owned ones)
    scalar E = 0;
    const label n = nOwned();
    for (label i = 0; i < n; ++i)
    {
        E += 0.5*mass_[i]*magSqr(v_[i])
           + 0.5/invInertia_[i]*magSqr(omega_[i]);
    }
    return E;
}



// ************************************************************************* //
