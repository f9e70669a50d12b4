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

    Per step and contact the loops read the pair's constants (indices,
    radii, R*, m*, the material pair's coefficients: pairConst_, made once
    per list build by makePairConstants, aligned with the pair list like
    the contact history) and the grains' positions and velocities; every
    kernel call is inlined (flatten). The geometry of a contact is
    contactGeometry::particleParticle from the pair's constants (the
    factory the per-contact construction also goes through) and
    particleWall: the results are bit for bit those of the per-contact
    construction (issue 17; bench/demCloud/README).

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "contactGeometry.H"
#include "contactForce.H"

// GCC and clang: inline every call of the contact loops' bodies (the
// kernel's normal, tangential, cohesion and rolling parts), so that the
// unused parts of contactForce and contactGeometry are not stored
#if defined(__GNUC__)
    #define DEMCLOUD_FLATTEN __attribute__((flatten))
#else
    #define DEMCLOUD_FLATTEN
#endif

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::makePairConstants()
{
    const contactMaterials& mat = law_.materials();

    pairConst_.setSize(pairs_.size());
    forAll(pairs_, k)
    {
        const label i = pairs_[k].i;
        const label j = pairs_[k].j;
        pairConstants& q = pairConst_[k];
        q.i = i;
        q.j = j;
        // The same expressions as contactGeometry::particleParticle
        q.RI = 0.5*d_[i];
        q.RJ = 0.5*d_[j];
        q.halfDSum = 0.5*(d_[i] + d_[j]);
        q.RSum = q.RI + q.RJ;
        q.Rstar = q.RI*q.RJ/(q.RI + q.RJ);
        q.mstar = mass_[i]*mass_[j]/(mass_[i] + mass_[j]);
        // A frozen partner has infinite mass
        if (frozen_[i])
        {
            q.mstar = mass_[j];
        }
        else if (frozen_[j])
        {
            q.mstar = mass_[i];
        }
        q.coeffs = &mat.pair(material_[i], material_[j]);
    }

    const UList<demWalls::element>& elems = walls_.elements();
    wallConst_.setSize(wallPairs_.size());
    forAll(wallPairs_, k)
    {
        const label i = wallPairs_[k].i;
        wallConstants& q = wallConst_[k];
        q.i = i;
        q.R = 0.5*d_[i];
        q.coeffs = &mat.pair(material_[i], elems[wallPairs_[k].w].material);
    }
    pairConstValid_ = true;
}


template<class Kernel>
DEMCLOUD_FLATTEN
void Foam::demCloud::pairLoop
(
    const Kernel& kernel,
    const scalar historyDeltaT
)
{
    const vector* __restrict__ x = x_.cdata();
    const vector* __restrict__ v = v_.cdata();
    const vector* __restrict__ w = omega_.cdata();
    vector* __restrict__ f = f_.data();
    vector* __restrict__ t = torque_.data();
    const pairConstants* __restrict__ pc = pairConst_.cdata();
    pairEntry* __restrict__ pe = pairs_.data();
    const label np = pairs_.size();
    // A pair is counted on the processor of its lower-id grain i
    // (decomposed: a pair across a boundary is on both)
    const label nOwn = nOwned();

    label nc = 0;
    for (label k = 0; k < np; ++k)
    {
        const pairConstants& q = pc[k];
        contactHistory& h = pe[k].history;
        const label i = q.i;
        const label j = q.j;
        const vector dx(x[i] - x[j]);
        const scalar r2 = magSqr(dx);
        // An intact bond is evaluated across a gap too (parallelBond; the
        // kernel decides: cohesion().bonded(), separate())
        const bool bonded = h.bond == contactHistory::bondState::intact;
        if (!bonded && r2 >= q.halfDSum*q.halfDSum)
        {
            h.resetSprings();
            kernel.cohesion().separate(h);
            continue;
        }

        const contactGeometry g
        (
            contactGeometry::particleParticle
            (
                dx, ::sqrt(r2), q.RI, q.RJ, q.RSum, q.Rstar, q.mstar,
                v[i], v[j], w[i], w[j]
            )
        );

        contactForce cf;
        kernel.evaluate(*q.coeffs, g, historyDeltaT, h, cf);

        f[i] += cf.force;
        f[j] -= cf.force;
        t[i] += cf.torqueI;
        t[j] += cf.torqueJ;
        if (g.overlap > 0 && i < nOwn)
        {
            ++nc;
        }
        if (bonded && h.bond != contactHistory::bondState::intact && i < nOwn)
        {
            ++nBrokenBonds_;
        }
    }
    nContacts_ = nc;
}


template<class Kernel>
DEMCLOUD_FLATTEN
void Foam::demCloud::wallLoop
(
    const Kernel& kernel,
    const scalar historyDeltaT
)
{
    const vector* __restrict__ x = x_.cdata();
    const vector* __restrict__ v = v_.cdata();
    const vector* __restrict__ w = omega_.cdata();
    const scalar* __restrict__ m = mass_.cdata();
    vector* __restrict__ f = f_.data();
    vector* __restrict__ t = torque_.data();
    const wallConstants* __restrict__ wc = wallConst_.cdata();
    wallEntry* __restrict__ we = wallPairs_.data();
    const label np = wallPairs_.size();
    const UList<demWalls::element>& elems = walls_.elements();

    label nw = 0;

    // Normals of the triangle contacts of the current grain, per wall,
    // for the shared-edge de-duplication
    constexpr label maxTri = 16;
    vector triNormal[maxTri];
    label triWall[maxTri];
    label nTri = 0;
    label lastI = -1;

    for (label k = 0; k < np; ++k)
    {
        const wallConstants& q = wc[k];
        contactHistory& h = we[k].history;
        const label i = q.i;
        if (i != lastI)
        {
            nTri = 0;
            lastI = i;
        }
        const demWalls::element& e = elems[we[k].w];
        const scalar R = q.R;
        vector wp, wn;
        bool interior;
        if (!walls_.near(e, x[i], R, wp, wn, interior))
        {
            h.resetSprings();
            kernel.cohesion().separate(h);
            continue;
        }

        if (e.type == demWalls::elementType::triangle)
        {
            bool duplicate = false;
            for (label l = 0; l < nTri; ++l)
            {
                if (triWall[l] == e.wall && (triNormal[l] & wn) > 1 - 1e-9)
                {
                    duplicate = true;
                    break;
                }
            }
            if (duplicate)
            {
                h.resetSprings();
                kernel.cohesion().separate(h);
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
                x[i], R, v[i], w[i], m[i], wp, wn, walls_.velocity(e)
            )
        );

        contactForce cf;
        kernel.evaluate(*q.coeffs, g, historyDeltaT, h, cf);
        f[i] += cf.force;
        t[i] += cf.torqueI;
        ++nw;
    }
    nWallContacts_ = nw;
}


template<class Kernel>
void Foam::demCloud::forceLoops
(
    const Kernel& kernel,
    const scalar historyDeltaT
)
{
    if (!pairConstValid_)
    {
        makePairConstants();
    }

    const label n = size();
    for (label i = 0; i < n; ++i)
    {
        f_[i] = mass_[i]*g_;
        torque_[i] = Zero;
    }

    pairLoop(kernel, historyDeltaT);
    wallLoop(kernel, historyDeltaT);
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
