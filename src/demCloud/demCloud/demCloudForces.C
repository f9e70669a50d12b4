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

    One function (contactLoops) holds both loops, so that the grain
    arrays are set up once. With contactBlocks (default true) and the law
    hertzMindlin + history + sjkr, none or cementedBond (healed none or
    sjkr) + no rolling, the grain-grain loop (contactBlockLoop) lists the
    touching pairs of a chunk of 128 list pairs and evaluates them two at a
    time (SSE2) or, with contactSimd avx2 (auto: where the processor has
    it), four at a time (contactBlocksAvx2, compiled for target "avx2"
    without FMA): hertzHistoryBlockLanes, the same operations per lane, so
    the same numbers as the composed kernel at either width; the forces
    are added in the pairs' order. A lane's grain data are loaded as rows
    of three doubles and transposed into lanes (hertzHistoryLanes::gather3,
    gather3Difference, gather4), and a block whose lanes are all in
    contact is added to the grain arrays from the registers (lane<L>,
    addTo, subtractFrom, store: the per-component sums of Foam::vector,
    lane after lane). The grain-wall loop with the same laws likewise
    (wallBlockLoop, wallBlocksAvx2: the walls' points and normals found
    pair by pair, hertzHistoryBlockLanes::evaluateWall).
    Any other law, or contactBlocks false, is the plain loop of the
    composed kernel (pairContact and the plain wall loop). Over 500
    lines: the loops are templates of the kernel instantiated here.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "contactGeometry.H"
#include "contactForce.H"
#include "hertzHistoryBlock.H"

// The four-lane block's vectors (32 bytes) pass between inline functions
// that are all inlined into contactBlocksAvx2 (target "avx2", flatten):
// GCC's note that such a call's ABI differs without AVX does not apply
#if defined(__GNUC__) && !defined(__clang__)
    #pragma GCC diagnostic ignored "-Wpsabi"
#endif

// GCC and clang: inline every call of the contact loops' bodies (the
// kernel's normal, tangential, cohesion and rolling parts), so that the
// unused parts of contactForce and contactGeometry are not stored
#if defined(__GNUC__)
    #define DEMCLOUD_FLATTEN __attribute__((flatten))
#else
    #define DEMCLOUD_FLATTEN
#endif

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The material lanes of a block (Y*, G*, the damping factors, friction:
//  broadcast where all lanes have one material pair, the same values)
//  and the cohesion pull of each lane (hertzHistoryBlockEvaluates::pull).
//  coeffs(l), history(l): lane l's material pair and contact history
template<int Width, class Input, class Kernel, class Coeffs, class History>
inline void gatherLaw
(
    Input& in,
    const Kernel& kernel,
    const Coeffs& coeffs,
    const History& history
)
{
    typedef typename hertzHistoryBlockLanes<Width>::ops ops;
    typedef hertzHistoryBlockEvaluates<Kernel> blockLaw;

    bool oneMaterialPair = true;
    for (label l = 1; l < Width; ++l)
    {
        oneMaterialPair = oneMaterialPair && &coeffs(l) == &coeffs(0);
    }
    if (oneMaterialPair)
    {
        const contactPairCoefficients& c = coeffs(0);
        in.Y = ops::broadcast(c.effectiveYoungsModulus);
        in.G = ops::broadcast(c.effectiveShearModulus);
        in.dampN = ops::broadcast(c.hertzNormalDamping);
        in.dampT = ops::broadcast(c.hertzTangentialDamping);
        in.mu = ops::broadcast(c.friction);
    }
    else
    {
        in.Y = ops::gather
        (
            [&](label l){ return coeffs(l).effectiveYoungsModulus; }
        );
        in.G = ops::gather
        (
            [&](label l){ return coeffs(l).effectiveShearModulus; }
        );
        in.dampN = ops::gather
        (
            [&](label l){ return coeffs(l).hertzNormalDamping; }
        );
        in.dampT = ops::gather
        (
            [&](label l){ return coeffs(l).hertzTangentialDamping; }
        );
        in.mu = ops::gather([&](label l){ return coeffs(l).friction; });
    }
    bool coh[Width];
    in.chi = ops::gather
    (
        [&](label l)
        {
            return blockLaw::pull
            (
                kernel.cohesion(), coeffs(l), history(l), coh[l]
            );
        }
    );
    in.cohesive = ops::gatherMask([&](label l){ return coh[l]; });
}


//- The wall point and normal of a grain-wall list pair, in the list's
//  order (the pairs of a grain consecutive): demWalls::near, and a
//  triangle whose normal a previous triangle contact of the same grain
//  and wall already has (a shared edge or vertex) not again
class wallContactFinder
{
    //- Normals of the triangle contacts of the current grain, per wall
    static constexpr label maxTri = 16;
    vector triNormal_[maxTri];
    label triWall_[maxTri];
    label nTri_ = 0;
    label lastI_ = -1;

public:

    //- Is grain i at x (radius R) in contact with element e? Its wall
    //  point and normal then in wp, wn
    inline bool find
    (
        const demWalls& walls,
        const demWalls::element& e,
        const label i,
        const vector& x,
        const scalar R,
        vector& wp,
        vector& wn
    )
    {
        if (i != lastI_)
        {
            nTri_ = 0;
            lastI_ = i;
        }
        bool interior;
        if (!walls.near(e, x, R, wp, wn, interior))
        {
            return false;
        }
        if (e.type == demWalls::elementType::triangle)
        {
            for (label l = 0; l < nTri_; ++l)
            {
                if (triWall_[l] == e.wall && (triNormal_[l] & wn) > 1 - 1e-9)
                {
                    return false;
                }
            }
            if (nTri_ < maxTri)
            {
                triNormal_[nTri_] = wn;
                triWall_[nTri_] = e.wall;
                ++nTri_;
            }
        }
        return true;
    }
};


//- The grain-wall pairs with the law Width contacts at a time
//  (hertzHistoryBlockLanes::evaluateWall): per chunk of touching pairs
//  the walls' points and normals found pair by pair in the list's order
//  (demWalls::near, the shared-edge de-duplication of the triangles),
//  the law in blocks, the forces added in the pairs' order: the sums and
//  numbers of the plain loop. WallConst: demCloud's wall constants
template<int Width, class Kernel, class WallConst>
inline void wallBlockLoop
(
    const Kernel& kernel,
    const scalar historyDeltaT,
    const demWalls& walls,
    const vector* __restrict__ x,
    const vector* __restrict__ v,
    const vector* __restrict__ w,
    const scalar* __restrict__ m,
    vector* __restrict__ f,
    vector* __restrict__ t,
    const WallConst* __restrict__ wc,
    neighbourList::wallEntry* __restrict__ we,
    const label np,
    label& nwTotal
)
{
    typedef hertzHistoryBlockLanes<Width> block;
    typedef typename block::ops ops;
    typedef hertzHistoryBlockEvaluates<Kernel> blockLaw;

    const UList<demWalls::element>& elems = walls.elements();
    const bool cohesion = blockLaw::cohesion;
    const bool reduce = kernel.tangentialReduce();

    const auto open = [&kernel](contactHistory& h)
    {
        h.resetSprings();
        kernel.cohesion().separate(h);
    };

    wallContactFinder finder;

    // The touching pairs of a chunk: index, wall normal, distance along
    // it (contactGeometry::particleWall), v_i - v_wall
    constexpr label chunk = 64;
    label kl[chunk + Width];
    scalar nb[3][chunk + Width];
    scalar db[chunk + Width];
    scalar vb[3][chunk + Width];

    label nw = 0;
    label k = 0;
    while (k < np)
    {
        label nt = 0;
        for (; k < np && nt < chunk; ++k)
        {
            const WallConst& q = wc[k];
            contactHistory& h = we[k].history;
            const label i = q.i;
            const demWalls::element& e = elems[we[k].w];
            vector wp, wn;
            if (!finder.find(walls, e, i, x[i], q.R, wp, wn))
            {
                open(h);
                continue;
            }

            // contactGeometry::particleWall's distance and velocity
            const vector vr(v[i] - walls.velocity(e));
            kl[nt] = k;
            db[nt] = (x[i] - wp) & wn;
            for (direction c = 0; c < 3; ++c)
            {
                nb[c][nt] = wn[c];
                vb[c][nt] = vr[c];
            }
            ++nt;
        }
        // A last block of fewer: its other lanes copies of the last
        // contact, unused
        for (label l = nt; l < nt + Width && nt; ++l)
        {
            kl[l] = kl[nt - 1];
            db[l] = db[nt - 1];
            for (direction c = 0; c < 3; ++c)
            {
                nb[c][l] = nb[c][nt - 1];
                vb[c][l] = vb[c][nt - 1];
            }
        }

        for (label b = 0; b < nt; b += Width)
        {
            const label* __restrict__ kb = kl + b;
            const auto coeffs =
                [wc, kb](const label l) -> const contactPairCoefficients&
            {
                return *wc[kb[l]].coeffs;
            };

            // The chunk's lanes as they are; per lane the three doubles of
            // omega and the spring, transposed into lanes
            typename block::wallInput in;
            for (direction d = 0; d < 3; ++d)
            {
                in.n[d] = ops::load(nb[d] + b);
                in.vr[d] = ops::load(vb[d] + b);
            }
            ops::gather3
            (
                [&](label l){ return w[wc[kb[l]].i].cdata(); },
                in.wI
            );
            ops::gather3
            (
                [&](label l)
                {
                    return we[kb[l]].history.shearDisplacement.cdata();
                },
                in.xi
            );
            in.distance = ops::load(db + b);
            in.R = ops::gather([&](label l){ return wc[kb[l]].R; });
            in.m = ops::gather([&](label l){ return m[wc[kb[l]].i]; });
            gatherLaw<Width>
            (
                in, kernel, coeffs,
                [we, kb](const label l) -> const contactHistory&
                {
                    return we[kb[l]].history;
                }
            );

            typename block::output out;
            block::evaluateWall(in, historyDeltaT, cohesion, reduce, out);

            const label nl = min(nt - b, label(Width));
            if (nl == Width && ops::all(out.overlap > ops::broadcast(0)))
            {
                // A whole block in contact: each lane's results from the
                // registers (lane<L>), the same sums in the pairs' order
                hertzHistoryLaneLoop<0, Width>::run
                (
                    [&](const auto lc)
                    {
                        constexpr int l = decltype(lc)::value;
                        const label i = wc[kb[l]].i;
                        ops::addTo(f[i].data(), ops::template lane<l>(out.F));
                        ops::addTo(t[i].data(), ops::template lane<l>(out.TI));
                        ops::store
                        (
                            we[kb[l]].history.shearDisplacement.data(),
                            ops::template lane<l>(out.xi)
                        );
                    }
                );
                nw += Width;
                continue;
            }
            for (label l = 0; l < nl; ++l)
            {
                const label i = wc[kb[l]].i;
                contactHistory& h = we[kb[l]].history;
                if (!(out.overlap[l] > 0))
                {
                    // As contactKernel::evaluate of an open contact (no
                    // bond in parallel in these laws): zero force added
                    open(h);
                    f[i] += vector::zero;
                    t[i] += vector::zero;
                    ++nw;
                    continue;
                }
                f[i] += vector(out.F[0][l], out.F[1][l], out.F[2][l]);
                t[i] += vector(out.TI[0][l], out.TI[1][l], out.TI[2][l]);
                h.shearDisplacement =
                    vector(out.xi[0][l], out.xi[1][l], out.xi[2][l]);
                ++nw;
            }
        }
    }

    nwTotal += nw;
}


#if defined(HERTZHISTORYBLOCK_AVX2)
//- wallBlockLoop<4> compiled for AVX2 (called only where the processor
//  has it)
template<class Kernel, class WallConst>
HERTZHISTORYBLOCK_TARGET_AVX2 DEMCLOUD_FLATTEN
void wallBlocksAvx2
(
    const Kernel& kernel,
    const scalar historyDeltaT,
    const demWalls& walls,
    const vector* __restrict__ x,
    const vector* __restrict__ v,
    const vector* __restrict__ w,
    const scalar* __restrict__ m,
    vector* __restrict__ f,
    vector* __restrict__ t,
    const WallConst* __restrict__ wc,
    neighbourList::wallEntry* __restrict__ we,
    const label np,
    label& nw
)
{
    wallBlockLoop<4>
    (
        kernel, historyDeltaT, walls, x, v, w, m, f, t, wc, we, np, nw
    );
}
#endif

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::demCloud::simdType Foam::demCloud::readContactSimd
(
    const dictionary& dict
)
{
    #if defined(HERTZHISTORYBLOCK_AVX2)
    const bool hasAvx2 = __builtin_cpu_supports("avx2");
    #else
    const bool hasAvx2 = false;
    #endif

    const word s(dict.getOrDefault<word>("contactSimd", "auto"));
    if (s == "auto")
    {
        return hasAvx2 ? simdType::avx2 : simdType::sse2;
    }
    if (s == "sse2")
    {
        return simdType::sse2;
    }
    if (s == "avx2")
    {
        if (!hasAvx2)
        {
            FatalIOErrorInFunction(dict)
                << "contactSimd avx2: this processor (or build) has no AVX2;"
                << " use auto or sse2 (the same results)"
                << exit(FatalIOError);
        }
        return simdType::avx2;
    }
    FatalIOErrorInFunction(dict)
        << "contactSimd " << s << ": expected auto, sse2 or avx2"
        << exit(FatalIOError);
    return simdType::sse2;
}


void Foam::demCloud::makePairConstants()
{
    const contactMaterials& mat = law_.materials();

    pairConst_.setSize(pairs_.size());
    forAll(pairs_, k)
    {
        const label i = pairs_[k].i;
        const label j = pairs_[k].j;
        pairConstants& q = pairConst_[k];
        q.oI = 3*i;
        q.oJ = 3*j;
        // The same expressions as contactGeometry::particleParticle
        q.RI = 0.5*d_[i];
        q.RJ = 0.5*d_[j];
        // The contact test's r^2 >= (0.5 (d_i + d_j))^2: the same product
        const scalar halfDSum = 0.5*(d_[i] + d_[j]);
        q.cutSqr = halfDSum*halfDSum;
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
inline void Foam::demCloud::pairContact
(
    const Kernel& kernel,
    const scalar historyDeltaT,
    const label k,
    label& nc
)
{
    const vector* __restrict__ x = x_.cdata();
    const vector* __restrict__ v = v_.cdata();
    const vector* __restrict__ w = omega_.cdata();
    vector* __restrict__ f = f_.data();
    vector* __restrict__ t = torque_.data();

    const pairConstants& q = pairConst_[k];
    pairEntry& p = pairs_[k];
    const label i = p.i;
    const label j = p.j;
    const vector dx(x[i] - x[j]);
    const scalar r2 = magSqr(dx);
    // An intact bond is evaluated across a gap too (parallelBond;
    // the kernel decides: cohesion().bonded(), separate())
    const bool bonded = p.bond == contactHistory::bondState::intact;
    // The whole history (the hot part and the cold store's), stored back
    contactHistory h(neighbours_.history(p));
    if (!bonded && r2 >= q.cutSqr)
    {
        h.resetSprings();
        kernel.cohesion().separate(h);
        neighbours_.setHistory(p, h);
        return;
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
    neighbours_.setHistory(p, h);

    f[i] += cf.force;
    f[j] -= cf.force;
    t[i] += cf.torqueI;
    t[j] += cf.torqueJ;
    // A pair is counted on the processor of its lower-id grain i
    // (decomposed: a pair across a boundary is on both)
    const label nOwn = nOwned();
    if (g.overlap > 0 && i < nOwn)
    {
        ++nc;
    }
    if (bonded && h.bond != contactHistory::bondState::intact && i < nOwn)
    {
        ++nBrokenBonds_;
    }
}


template<int Width, class Kernel>
inline void Foam::demCloud::contactBlockLoop
(
    const Kernel& kernel,
    const scalar historyDeltaT,
    label& ncTotal
)
{
    // The law Width contacts at a time (hertzHistoryBlockLanes): per chunk
    // of pairs the touching ones listed, then evaluated in blocks and
    // added in the pairs' order (the sums of the plain loop). cementedBond:
    // an intact bond is evaluated across a gap (it breaks when open,
    // counted); other laws: an intact bond (a state read) ends the chunk
    // and goes through the kernel (pairContact)
    typedef hertzHistoryBlockLanes<Width> block;
    typedef typename block::ops ops;
    typedef typename block::lanes lanes;
    typedef hertzHistoryBlockEvaluates<Kernel> blockLaw;
    // (Instantiated for every kernel, called for the block laws)
    static_assert
    (
        !blockLaw::value || blockLaw::separateIsNoOpUnbonded,
        "a block law whose separate() acts on a contact without an intact"
        " bond: call it for the open pairs of contactBlockLoop"
    );

    vector* __restrict__ f = f_.data();
    vector* __restrict__ t = torque_.data();
    // The grain arrays as doubles (pairConstants::oI, oJ: 3 i, 3 j)
    const scalar* __restrict__ xs = x_.cdata()->cdata();
    const scalar* __restrict__ vs = v_.cdata()->cdata();
    const scalar* __restrict__ ws = omega_.cdata()->cdata();
    scalar* const fs = f->data();
    scalar* const ts = t->data();
    const pairConstants* __restrict__ pc = pairConst_.cdata();
    pairEntry* __restrict__ pe = pairs_.data();
    const label np = pairs_.size();
    const label nOwn = nOwned();
    const label oOwn = 3*nOwn;
    const bool allOwned = nOwn == size();
    // The contacts: counted here (a register) per chunk, the touching
    // pairs less those of a ghost grain i (decomposed) and the open lanes;
    // added to ncTotal at the end
    label nc = 0;

    // A chunk of list pairs holds at most as many touching ones: one
    // bound for the test loop (about 80 touching pairs per chunk of 128
    // list pairs on the settled beds)
    constexpr label chunk = 128;
    label touching[chunk + Width];
    const bool cohesion = blockLaw::cohesion;
    const bool bonds = blockLaw::bonds;
    const bool reduce = kernel.tangentialReduce();

    label k = 0;
    while (k < np)
    {
        label nt = 0;
        bool bondedPair = false;
        const label kEnd = min(np, k + chunk);
        for (; k < kEnd; ++k)
        {
            const pairConstants& q = pc[k];
            const bool intact =
                pe[k].bond == contactHistory::bondState::intact;
            if (intact && !bonds)
            {
                bondedPair = true;
                break;
            }
            if (!intact)
            {
                if (ops::distanceSqr(xs + q.oI, xs + q.oJ) >= q.cutSqr)
                {
                    // The springs reset; separate() of a contact without
                    // an intact bond does nothing in the block laws, so it
                    // is not called (separateIsNoOpUnbonded, asserted)
                    neighbours_.resetSprings(pe[k]);
                    continue;
                }
            }
            touching[nt++] = k;
        }
        // A last block of fewer: its other lanes copies of the last pair,
        // unused
        for (label l = nt; l < nt + Width && nt; ++l)
        {
            touching[l] = touching[nt - 1];
        }
        // A pair is counted on the processor of its lower-id grain i
        // (decomposed: a pair across a boundary is on both)
        nc += nt;
        if (!allOwned)
        {
            for (label l = 0; l < nt; ++l)
            {
                nc -= (pc[touching[l]].oI >= oOwn);
            }
        }

        for (label b = 0; b < nt; b += Width)
        {
            const label* __restrict__ kl = touching + b;
            const auto pair = [pc, kl](const label l) -> const pairConstants&
            {
                return pc[kl[l]];
            };
            const auto coeffs =
                [pc, kl](const label l) -> const contactPairCoefficients&
            {
                return *pc[kl[l]].coeffs;
            };

            // The lanes' grains (one index register per lane for x, v and
            // omega); per lane its three doubles, transposed into lanes
            label oI[Width], oJ[Width];
            for (label l = 0; l < Width; ++l)
            {
                oI[l] = pair(l).oI;
                oJ[l] = pair(l).oJ;
            }

            typename block::input in;
            ops::gather3Difference
            (
                [&](label l){ return xs + oI[l]; },
                [&](label l){ return xs + oJ[l]; },
                in.dx
            );
            ops::gather3Difference
            (
                [&](label l){ return vs + oI[l]; },
                [&](label l){ return vs + oJ[l]; },
                in.vr
            );
            ops::gather3([&](label l){ return ws + oI[l]; }, in.wI);
            ops::gather3([&](label l){ return ws + oJ[l]; }, in.wJ);
            ops::gather3
            (
                [&](label l){ return pe[kl[l]].shearDisplacement.cdata(); },
                in.xi
            );
            {
                // R_i, R_j, R_i + R_j, R* (consecutive in pairConstants)
                lanes R[4];
                ops::gather4([&](label l){ return &pair(l).RI; }, R);
                in.RI = R[0];
                in.RJ = R[1];
                in.RSum = R[2];
                in.Rstar = R[3];
            }
            in.mstar = ops::gather([&](label l){ return pair(l).mstar; });
            // One material pair in every lane (a bed of one material):
            // its coefficients broadcast, the same values as gathered
            gatherLaw<Width>
            (
                in, kernel, coeffs,
                [this, pe, kl](const label l)
                {
                    return neighbours_.history(pe[kl[l]]);
                }
            );

            typename block::output out;
            block::evaluate(in, historyDeltaT, cohesion, reduce, out);

            const label nl = min(nt - b, label(Width));
            if (nl == Width && ops::all(out.overlap > ops::broadcast(0)))
            {
                // A whole block in contact: each lane's results from the
                // registers (lane<L>), the same sums in the pairs' order
                hertzHistoryLaneLoop<0, Width>::run
                (
                    [&](const auto lc)
                    {
                        constexpr int l = decltype(lc)::value;
                        const pairConstants& q = pc[kl[l]];
                        const auto F = ops::template lane<l>(out.F);
                        ops::addTo(fs + q.oI, F);
                        ops::subtractFrom(fs + q.oJ, F);
                        ops::addTo(ts + q.oI, ops::template lane<l>(out.TI));
                        ops::addTo(ts + q.oJ, ops::template lane<l>(out.TJ));
                        ops::store
                        (
                            pe[kl[l]].shearDisplacement.data(),
                            ops::template lane<l>(out.xi)
                        );
                    }
                );
                continue;
            }

            for (label l = 0; l < nl; ++l)
            {
                const pairConstants& q = pc[kl[l]];
                pairEntry& p = pe[kl[l]];
                if (!(out.overlap[l] > 0))
                {
                    // Not a contact (counted above)
                    nc -= (q.oI < oOwn);
                    contactHistory h(neighbours_.history(p));
                    const bool intact =
                        h.bond == contactHistory::bondState::intact;
                    h.resetSprings();
                    kernel.cohesion().separate(h);
                    neighbours_.setHistory(p, h);
                    if
                    (
                        intact
                     && h.bond != contactHistory::bondState::intact
                     && q.oI < oOwn
                    )
                    {
                        ++nBrokenBonds_;
                    }
                    continue;
                }
                const vector F(out.F[0][l], out.F[1][l], out.F[2][l]);
                f[p.i] += F;
                f[p.j] -= F;
                t[p.i] += vector(out.TI[0][l], out.TI[1][l], out.TI[2][l]);
                t[p.j] += vector(out.TJ[0][l], out.TJ[1][l], out.TJ[2][l]);
                p.shearDisplacement =
                    vector(out.xi[0][l], out.xi[1][l], out.xi[2][l]);
            }
        }

        if (bondedPair)
        {
            pairContact(kernel, historyDeltaT, k, nc);
            ++k;
        }
    }

    ncTotal += nc;
}


#if defined(HERTZHISTORYBLOCK_AVX2)
template<class Kernel>
DEMCLOUD_FLATTEN
void Foam::demCloud::contactBlocksAvx2
(
    const Kernel& kernel,
    const scalar historyDeltaT,
    label& nc
)
{
    contactBlockLoop<4>(kernel, historyDeltaT, nc);
}
#endif


template<class Kernel>
DEMCLOUD_FLATTEN
void Foam::demCloud::contactLoops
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

    // A contact that is open: no force, the springs forgotten, the
    // cohesion model told (a cemented bond breaks)
    const auto open = [&kernel](contactHistory& h)
    {
        h.resetSprings();
        kernel.cohesion().separate(h);
    };

    // The grain-grain pairs
    {
        label nc = 0;
        typedef hertzHistoryBlockEvaluates<Kernel> blockLaw;
        if
        (
            !contactBlocks_ || !blockLaw::value
         || !blockLaw::available(kernel.cohesion())
        )
        {
            const label np = pairs_.size();
            for (label k = 0; k < np; ++k)
            {
                pairContact(kernel, historyDeltaT, k, nc);
            }
        }
        #if defined(HERTZHISTORYBLOCK_AVX2)
        else if (contactSimd_ == simdType::avx2)
        {
            contactBlocksAvx2(kernel, historyDeltaT, nc);
        }
        #endif
        else
        {
            contactBlockLoop<2>(kernel, historyDeltaT, nc);
        }
        nContacts_ = nc;
    }

    // The grain-wall pairs
    {
        const scalar* __restrict__ m = mass_.cdata();
        const wallConstants* __restrict__ wc = wallConst_.cdata();
        wallEntry* __restrict__ we = wallPairs_.data();
        const label np = wallPairs_.size();
        const UList<demWalls::element>& elems = walls_.elements();

        label nw = 0;

        typedef hertzHistoryBlockEvaluates<Kernel> blockLaw;
        if
        (
            contactBlocks_ && blockLaw::value
         && blockLaw::available(kernel.cohesion())
        )
        {
            #if defined(HERTZHISTORYBLOCK_AVX2)
            if (contactSimd_ == simdType::avx2)
            {
                wallBlocksAvx2
                (
                    kernel, historyDeltaT, walls_, x, v, w, m, f, t, wc, we,
                    np, nw
                );
            }
            else
            #endif
            {
                wallBlockLoop<2>
                (
                    kernel, historyDeltaT, walls_, x, v, w, m, f, t, wc, we,
                    np, nw
                );
            }
            nWallContacts_ = nw;
            return;
        }

        wallContactFinder finder;

        for (label k = 0; k < np; ++k)
        {
            const wallConstants& q = wc[k];
            contactHistory& h = we[k].history;
            const label i = q.i;
            const demWalls::element& e = elems[we[k].w];
            vector wp, wn;
            if (!finder.find(walls_, e, i, x[i], q.R, wp, wn))
            {
                open(h);
                continue;
            }

            const contactGeometry g
            (
                contactGeometry::particleWall
                (
                    x[i], q.R, v[i], w[i], m[i], wp, wn, walls_.velocity(e)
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

    contactLoops(kernel, historyDeltaT);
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
