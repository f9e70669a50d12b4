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
    The contact force loops of demCloud, compiled once per contact kernel
    of micpCohesion's contactLaw::visit: once per combination of built-in
    models (no virtual call in the loops) and once for the generic kernel
    of models from user libraries (one virtual call per model per contact).

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "contactGeometry.H"
#include "contactForce.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Kernel>
void Foam::demCloud::forceLoops
(
    const Kernel& kernel,
    const scalar historyDeltaT
)
{
    const label n = size();

    for (label i = 0; i < n; ++i)
    {
        f_[i] = mass_[i]*g_;
        torque_[i] = Zero;
    }

    label nc = 0;

    // Particle-particle
    for (pairEntry& p : pairs_)
    {
        const label i = p.i;
        const label j = p.j;
        const vector dx(x_[i] - x_[j]);
        const scalar Rsum = 0.5*(d_[i] + d_[j]);
        // An intact bond is evaluated across a gap too (parallelBond; the
        // kernel decides: cohesion().bonded(), separate())
        const bool bonded =
            p.history.bond == contactHistory::bondState::intact;
        if (!bonded && magSqr(dx) >= Rsum*Rsum)
        {
            p.history.resetSprings();
            kernel.cohesion().separate(p.history);
            continue;
        }

        contactGeometry g
        (
            contactGeometry::particleParticle
            (
                x_[i], x_[j], 0.5*d_[i], 0.5*d_[j], v_[i], v_[j],
                omega_[i], omega_[j], mass_[i], mass_[j]
            )
        );
        // A frozen partner has infinite mass
        if (frozen_[i])
        {
            g.effectiveMass = mass_[j];
        }
        else if (frozen_[j])
        {
            g.effectiveMass = mass_[i];
        }

        contactForce cf;
        kernel.evaluate
        (
            law_.materials().pair(material_[i], material_[j]),
            g,
            historyDeltaT,
            p.history,
            cf
        );

        f_[i] += cf.force;
        f_[j] -= cf.force;
        torque_[i] += cf.torqueI;
        torque_[j] += cf.torqueJ;
        if (g.overlap > 0)
        {
            ++nc;
        }
        if (bonded && p.history.bond != contactHistory::bondState::intact)
        {
            ++nBrokenBonds_;
        }
    }
    nContacts_ = nc;

    // Particle-wall
    const UList<demWalls::element>& elems = walls_.elements();
    label nw = 0;

    // Normals of the triangle contacts of the current grain, per wall,
    // for the shared-edge de-duplication
    constexpr label maxTri = 16;
    vector triNormal[maxTri];
    label triWall[maxTri];
    label nTri = 0;
    label lastI = -1;

    for (wallEntry& p : wallPairs_)
    {
        const label i = p.i;
        if (i != lastI)
        {
            nTri = 0;
            lastI = i;
        }
        const demWalls::element& e = elems[p.w];
        const scalar R = 0.5*d_[i];
        vector wp, wn;
        bool interior;
        if (!walls_.near(e, x_[i], R, wp, wn, interior))
        {
            p.history.resetSprings();
            kernel.cohesion().separate(p.history);
            continue;
        }

        if (e.type == demWalls::elementType::triangle)
        {
            bool duplicate = false;
            for (label k = 0; k < nTri; ++k)
            {
                if (triWall[k] == e.wall && (triNormal[k] & wn) > 1 - 1e-9)
                {
                    duplicate = true;
                    break;
                }
            }
            if (duplicate)
            {
                p.history.resetSprings();
            kernel.cohesion().separate(p.history);
                continue;
            }
            if (nTri < maxTri)
            {
                triNormal[nTri] = wn;
                triWall[nTri] = e.wall;
                ++nTri;
            }
        }

        const contactGeometry g
        (
            contactGeometry::particleWall
            (
                x_[i], R, v_[i], omega_[i], mass_[i], wp, wn,
                walls_.velocity(e)
            )
        );

        contactForce cf;
        kernel.evaluate
        (
            law_.materials().pair(material_[i], e.material),
            g,
            historyDeltaT,
            p.history,
            cf
        );
        f_[i] += cf.force;
        torque_[i] += cf.torqueI;
        ++nw;
    }
    nWallContacts_ = nw;
}


void Foam::demCloud::computeForces(const scalar historyDeltaT)
{
    law_.visit
    (
        [&](const auto& kernel)
        {
            this->forceLoops(kernel, historyDeltaT);
        }
    );
}


// ************************************************************************* //
