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

Class
    Foam::hertzHistoryBlockLanes

Group
    grpMicpCohesion

Description
    The composed contact law hertzMindlin + tangential history + sjkr, no
    cohesion or cementedBond (healed none or sjkr) + no rolling resistance
    of Width particle-particle contacts at a time (issue 17): the pairs'
    positions, velocities, springs and constants gathered into lanes
    (structure of arrays; GCC vector extensions), the law evaluated without
    branches (sliding and the open lanes by masks), the results scattered
    back by the caller in the pairs' order. evaluateWall: the same law of
    Width grain-wall contacts (contactGeometry::particleWall: the wall's
    normal and the centre's distance along it given, R* = R_i, m* = m_i,
    no spin of the wall, the SJKR area of a plane); both share law().

    The lanes' gathers and scatters (hertzHistoryLanes: gather3,
    gather3Difference, gather4, load, lane<L>; hertzHistoryLaneVectors:
    addTo, subtractFrom, store, distanceSqr) move doubles or do the one
    operation per component of the scalar code, so they change no bit
    (unit test hertzHistoryLanesTest).

    Two widths: hertzHistoryBlock (2 lanes, 16-byte vectors: SSE2, the
    x86-64 baseline, so any x86-64 processor; elsewhere plain code) and
    hertzHistoryBlockAvx2 (4 lanes, 32-byte vectors, x86-64 GCC or clang
    only): its square root is an AVX instruction, so it must be inlined
    into a function of target "avx2" (demCloud::contactBlocksAvx2, chosen
    at run time by __builtin_cpu_supports("avx2"); demCloud's contactSimd
    forces either).

    The same law as contactKernel::evaluate with those kernels, each lane
    the same floating-point operations in the same order (hertzMindlin.H,
    tangentialHistory.H, sjkr.H, contactGeometry::particleParticle): bit
    for bit the composed kernel's forces, torques and springs at either
    width (unit test hertzHistoryBlockTest; the settled 514-grain bed of
    bench/liggghts after 20,000 steps: every file of the time folder the
    same with demCloud's contactBlocks on and off and contactSimd sse2 and
    avx2, bench/demCloud/README), as long as the compiler does not contract
    a*b + c into a fused multiply-add: the project's flags have no -march
    and the AVX2 target is "avx2" without "fma", so no FMA (the unit test
    fails with "avx2,fma").

    A lane of overlap <= 0 (a pair the cloud's cut-off admitted at the
    round-off of R_i + R_j) gives no force and is reported open: the caller
    then clears its springs as the composed kernel does. Every lane's
    arithmetic is kept finite (square roots of clamped arguments, guarded
    divisions), so that the unused results raise no floating-point trap.

SourceFiles
    hertzHistoryBlock.H

\*---------------------------------------------------------------------------*/

#ifndef hertzHistoryBlock_H
#define hertzHistoryBlock_H

#include "contactKernel.H"
#include "hertzMindlin.H"
#include "tangentialHistory.H"
#include "sjkr.H"
#include "noCohesion.H"
#include "cementedBond.H"
#include "noRollingResistance.H"

#if defined(__SSE2__)
    #include <emmintrin.h>
#endif

// The four-lane block (AVX2) where GCC or clang compile for x86-64: its
// functions carry the target attribute, the caller dispatches at run time
// (__builtin_cpu_supports). No FMA: a*b + c stays two roundings, so that
// both widths give the same doubles on every x86-64 processor
#if defined(__x86_64__) && defined(__GNUC__)
    #define HERTZHISTORYBLOCK_AVX2 1
    #define HERTZHISTORYBLOCK_TARGET_AVX2 __attribute__((target("avx2")))
    #include <immintrin.h>
#else
    #define HERTZHISTORYBLOCK_TARGET_AVX2
#endif

#include <cmath>
#include <cstring>
#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Is the cohesion kernel's separate() kernelBase's (nothing done)?
template<class CohesionKernel>
struct hertzHistorySeparateIsKernelBase
:
    public std::is_same
    <
        decltype(&CohesionKernel::separate),
        decltype(&cohesionModel::kernelBase::separate)
    >
{};


//- The hertzHistoryBlock::evaluates of a law whose contacts all have the
//  material pair's SJKR pull (Cohesion) or none; InBlocks: in blocks at all
template<bool InBlocks, bool Cohesion>
struct hertzHistoryBlockPull
{
    static constexpr bool value = InBlocks;
    static constexpr bool cohesion = Cohesion;
    static constexpr bool bonds = false;

    //- Does separate() do nothing to a contact without an intact bond
    //  (so the block loop need not call it)? The specialisations say
    static constexpr bool separateIsNoOpUnbonded = false;

    template<class CohesionKernel>
    static bool available(const CohesionKernel&)
    {
        return InBlocks;
    }

    template<class CohesionKernel>
    static scalar pull
    (
        const CohesionKernel&,
        const contactPairCoefficients& c,
        const contactHistory&,
        bool& cohesive
    )
    {
        cohesive = Cohesion;
        return Cohesion ? c.cohesionEnergyDensity : 0;
    }
};


//- Which composed kernels the block evaluates: value; cohesion (an SJKR
//  pull in some lanes); bonds (cementedBond: an intact bond is evaluated
//  across a gap and breaks when open); separateIsNoOpUnbonded (the
//  cohesion kernel's separate() leaves a contact without an intact bond
//  as it is); available(cohesion kernel) at run time; the pull of a
//  contact (chi, and whether there is one) by pull(cohesion kernel, c, h).
//  None but the specialisations below.
template<class Kernel>
struct hertzHistoryBlockEvaluates
:
    public hertzHistoryBlockPull<false, false>
{};


// The four-lane functions return 32-byte vectors: GCC warns that the ABI
// of such a call differs with and without AVX. They are inline and are
// inlined into the AVX2 callers (flatten): no such call is made
#if defined(__GNUC__) && !defined(__clang__)
    #pragma GCC diagnostic push
    #pragma GCC diagnostic ignored "-Wpsabi"
#endif

/*---------------------------------------------------------------------------*\
                   Class hertzHistoryLaneVectors Declaration
\*---------------------------------------------------------------------------*/

//- One lane's 3-vector of a block's results (x, y in xy, z in the low
//  double of z with SSE2) and its sums into the grain arrays: the same
//  per-component additions as Foam::vector's += and -=
struct hertzHistoryLaneVectors
{
    #if defined(__SSE2__)
    struct vec3
    {
        __m128d xy, z;
    };

    //- p[c] = p[c] + a[c], c < 3
    static inline void addTo(scalar* p, const vec3& a)
    {
        _mm_storeu_pd(p, _mm_add_pd(_mm_loadu_pd(p), a.xy));
        _mm_store_sd(p + 2, _mm_add_sd(_mm_load_sd(p + 2), a.z));
    }

    //- p[c] = p[c] - a[c], c < 3
    static inline void subtractFrom(scalar* p, const vec3& a)
    {
        _mm_storeu_pd(p, _mm_sub_pd(_mm_loadu_pd(p), a.xy));
        _mm_store_sd(p + 2, _mm_sub_sd(_mm_load_sd(p + 2), a.z));
    }

    //- p[c] = a[c], c < 3
    static inline void store(scalar* p, const vec3& a)
    {
        _mm_storeu_pd(p, a.xy);
        _mm_store_sd(p + 2, a.z);
    }

    //- |a - b|^2 of the 3-vectors at a and b as Foam::magSqr sums it:
    //  (d_x^2 + d_y^2) + d_z^2 (x and y one pair of lanes)
    static inline scalar distanceSqr(const scalar* a, const scalar* b)
    {
        const __m128d dxy = _mm_sub_pd(_mm_loadu_pd(a), _mm_loadu_pd(b));
        const __m128d dz = _mm_sub_sd(_mm_load_sd(a + 2), _mm_load_sd(b + 2));
        const __m128d sxy = _mm_mul_pd(dxy, dxy);
        return _mm_cvtsd_f64
        (
            _mm_add_sd
            (
                _mm_add_sd(sxy, _mm_unpackhi_pd(sxy, sxy)),
                _mm_mul_sd(dz, dz)
            )
        );
    }
    #else
    struct vec3
    {
        scalar x, y, z;
    };

    static inline void addTo(scalar* p, const vec3& a)
    {
        p[0] = p[0] + a.x;
        p[1] = p[1] + a.y;
        p[2] = p[2] + a.z;
    }

    static inline void subtractFrom(scalar* p, const vec3& a)
    {
        p[0] = p[0] - a.x;
        p[1] = p[1] - a.y;
        p[2] = p[2] - a.z;
    }

    static inline void store(scalar* p, const vec3& a)
    {
        p[0] = a.x;
        p[1] = a.y;
        p[2] = a.z;
    }

    static inline scalar distanceSqr(const scalar* a, const scalar* b)
    {
        const scalar dx = a[0] - b[0];
        const scalar dy = a[1] - b[1];
        const scalar dz = a[2] - b[2];
        return (dx*dx + dy*dy) + dz*dz;
    }
    #endif
};


//- f(std::integral_constant<int, L>()) for L = First, ..., Width - 1: a
//  block's lanes unrolled, each lane's number a constant (for lane<L>)
template<int First, int Width>
struct hertzHistoryLaneLoop
{
    template<class F>
    static inline void run(const F& f)
    {
        f(std::integral_constant<int, First>());
        hertzHistoryLaneLoop<First + 1, Width>::run(f);
    }
};

template<int Width>
struct hertzHistoryLaneLoop<Width, Width>
{
    template<class F>
    static inline void run(const F&)
    {}
};


/*---------------------------------------------------------------------------*\
                      Class hertzHistoryLanes Declaration
\*---------------------------------------------------------------------------*/

//- The lane vectors of a block of Width contacts and the operations that
//  are not GCC vector-extension operators (the square root, any, all, the
//  gather of a lane per contact; gather3, gather3Difference, gather4: the
//  lanes of 3 or 4 consecutive doubles per contact, e.g. a grain's
//  position, transposed; lane<L>: contact L's 3-vector of a result)
template<int Width>
struct hertzHistoryLanes;


//- Two lanes: SSE2, the x86-64 baseline (or two scalars elsewhere)
template<>
struct hertzHistoryLanes<2>
:
    public hertzHistoryLaneVectors
{
    typedef double lanes __attribute__((vector_size(16)));
    typedef decltype(lanes() > lanes()) laneMask;

    static inline lanes broadcast(const scalar s)
    {
        return lanes{s, s};
    }

    //- The lanes {p[0], ..., p[1]} (consecutive doubles)
    static inline lanes load(const scalar* p)
    {
        lanes r;
        std::memcpy(&r, p, sizeof(r));
        return r;
    }

    //- The lane vector {f(0), f(1)}
    template<class F>
    static inline lanes gather(const F& f)
    {
        return lanes{f(0), f(1)};
    }

    //- The mask {b(0), b(1)}
    template<class F>
    static inline laneMask gatherMask(const F& b)
    {
        return laneMask{b(0) ? -1L : 0L, b(1) ? -1L : 0L};
    }

    static inline lanes sqrt(const lanes& a)
    {
        #if defined(__SSE2__)
        return lanes(_mm_sqrt_pd(__m128d(a)));
        #else
        return lanes{std::sqrt(a[0]), std::sqrt(a[1])};
        #endif
    }

    static inline bool any(const laneMask& m)
    {
        return (m[0] | m[1]) != 0;
    }

    static inline bool all(const laneMask& m)
    {
        return (m[0] & m[1]) != 0;
    }

    //- r[c] = {p(0)[c], p(1)[c]}, c < 3 (p(l): contact l's doubles)
    template<class P>
    static inline void gather3(const P& p, lanes r[3])
    {
        const scalar* p0 = p(0);
        const scalar* p1 = p(1);
        for (int c = 0; c < 3; ++c)
        {
            r[c] = lanes{p0[c], p1[c]};
        }
    }

    //- r[c] = {a(0)[c], a(1)[c]} - {b(0)[c], b(1)[c]}, c < 3
    template<class A, class B>
    static inline void gather3Difference(const A& a, const B& b, lanes r[3])
    {
        lanes ra[3], rb[3];
        gather3(a, ra);
        gather3(b, rb);
        for (int c = 0; c < 3; ++c)
        {
            r[c] = ra[c] - rb[c];
        }
    }

    //- r[c] = {p(0)[c], p(1)[c]}, c < 4
    template<class P>
    static inline void gather4(const P& p, lanes r[4])
    {
        const scalar* p0 = p(0);
        const scalar* p1 = p(1);
        for (int c = 0; c < 4; ++c)
        {
            r[c] = lanes{p0[c], p1[c]};
        }
    }

    typedef hertzHistoryLaneVectors::vec3 vec3;

    //- Contact L's 3-vector of r: {r[0][L], r[1][L], r[2][L]}
    template<int L>
    static inline vec3 lane(const lanes r[3])
    {
        #if defined(__SSE2__)
        const __m128d r0(r[0]), r1(r[1]), r2(r[2]);
        return
            L == 0
          ? vec3{_mm_unpacklo_pd(r0, r1), r2}
          : vec3{_mm_unpackhi_pd(r0, r1), _mm_unpackhi_pd(r2, r2)};
        #else
        return vec3{r[0][L], r[1][L], r[2][L]};
        #endif
    }
};


#if defined(HERTZHISTORYBLOCK_AVX2)

//- Four lanes: AVX2 (x86-64 only; the square root an AVX instruction, so
//  the block code must be inlined into a function of target "avx2",
//  called only where the processor has it: demCloud's contactSimd)
template<>
struct hertzHistoryLanes<4>
:
    public hertzHistoryLaneVectors
{
    typedef double lanes __attribute__((vector_size(32)));
    typedef decltype(lanes() > lanes()) laneMask;

    static inline lanes broadcast(const scalar s)
    {
        return lanes{s, s, s, s};
    }

    //- The lanes {p[0], ..., p[3]} (consecutive doubles)
    static inline lanes load(const scalar* p)
    {
        lanes r;
        std::memcpy(&r, p, sizeof(r));
        return r;
    }

    template<class F>
    static inline lanes gather(const F& f)
    {
        return lanes{f(0), f(1), f(2), f(3)};
    }

    template<class F>
    static inline laneMask gatherMask(const F& b)
    {
        return laneMask
        {
            b(0) ? -1L : 0L, b(1) ? -1L : 0L,
            b(2) ? -1L : 0L, b(3) ? -1L : 0L
        };
    }

    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline lanes sqrt(const lanes& a)
    {
        return lanes(_mm256_sqrt_pd(__m256d(a)));
    }

    static inline bool any(const laneMask& m)
    {
        return ((m[0] | m[1]) | (m[2] | m[3])) != 0;
    }

    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline bool all(const laneMask& m)
    {
        return _mm256_movemask_pd(__m256d(m)) == 0xf;
    }

    //- The 4 x 4 transpose of the rows a[l]: r[c][l] = a[l][c], c < n
    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline void transpose
    (
        const __m256d a[4],
        lanes r[],
        const int n
    )
    {
        const __m256d t0 = _mm256_unpacklo_pd(a[0], a[1]);
        const __m256d t1 = _mm256_unpackhi_pd(a[0], a[1]);
        const __m256d t2 = _mm256_unpacklo_pd(a[2], a[3]);
        const __m256d t3 = _mm256_unpackhi_pd(a[2], a[3]);
        r[0] = lanes(_mm256_permute2f128_pd(t0, t2, 0x20));
        r[1] = lanes(_mm256_permute2f128_pd(t1, t3, 0x20));
        r[2] = lanes(_mm256_permute2f128_pd(t0, t2, 0x31));
        if (n > 3)
        {
            r[3] = lanes(_mm256_permute2f128_pd(t1, t3, 0x31));
        }
    }

    //- The loads of 3 doubles: the fourth masked (0, nothing read)
    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline __m256d load3(const scalar* p)
    {
        return _mm256_maskload_pd(p, _mm256_set_epi64x(0, -1, -1, -1));
    }

    //- r[c] = {p(0)[c], ..., p(3)[c]}, c < 3 (p(l): contact l's doubles)
    template<class P>
    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline void gather3(const P& p, lanes r[3])
    {
        const __m256d a[4] =
        {
            load3(p(0)), load3(p(1)), load3(p(2)), load3(p(3))
        };
        transpose(a, r, 3);
    }

    //- r[c] = {a(0)[c] - b(0)[c], ...}, c < 3: each lane's difference
    //  before the transpose (the same subtractions)
    template<class A, class B>
    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline void gather3Difference(const A& a, const B& b, lanes r[3])
    {
        const __m256d d[4] =
        {
            _mm256_sub_pd(load3(a(0)), load3(b(0))),
            _mm256_sub_pd(load3(a(1)), load3(b(1))),
            _mm256_sub_pd(load3(a(2)), load3(b(2))),
            _mm256_sub_pd(load3(a(3)), load3(b(3)))
        };
        transpose(d, r, 3);
    }

    //- r[c] = {p(0)[c], ..., p(3)[c]}, c < 4
    template<class P>
    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline void gather4(const P& p, lanes r[4])
    {
        const __m256d a[4] =
        {
            _mm256_loadu_pd(p(0)), _mm256_loadu_pd(p(1)),
            _mm256_loadu_pd(p(2)), _mm256_loadu_pd(p(3))
        };
        transpose(a, r, 4);
    }

    typedef hertzHistoryLaneVectors::vec3 vec3;

    //- Contact L's 3-vector of r: {r[0][L], r[1][L], r[2][L]}
    template<int L>
    HERTZHISTORYBLOCK_TARGET_AVX2
    static inline vec3 lane(const lanes r[3])
    {
        // {r0[0] r1[0] | r0[2] r1[2]} and {r0[1] r1[1] | r0[3] r1[3]}
        const __m256d lo = _mm256_unpacklo_pd(__m256d(r[0]), __m256d(r[1]));
        const __m256d hi = _mm256_unpackhi_pd(__m256d(r[0]), __m256d(r[1]));
        const __m128d z =
            L < 2
          ? _mm256_castpd256_pd128(__m256d(r[2]))
          : _mm256_extractf128_pd(__m256d(r[2]), 1);
        const __m128d xy =
            L == 0 ? _mm256_castpd256_pd128(lo)
          : L == 1 ? _mm256_castpd256_pd128(hi)
          : L == 2 ? _mm256_extractf128_pd(lo, 1)
          : _mm256_extractf128_pd(hi, 1);
        return vec3{xy, L % 2 == 0 ? z : _mm_unpackhi_pd(z, z)};
    }
};

#endif


/*---------------------------------------------------------------------------*\
                    Class hertzHistoryBlockLanes Declaration
\*---------------------------------------------------------------------------*/

template<int Width>
class hertzHistoryBlockLanes
{
public:

    // Public Data Types

        //- The lane operations
        typedef hertzHistoryLanes<Width> ops;

        //- Width doubles, one per contact
        typedef typename ops::lanes lanes;

        //- A mask per lane (all bits set: true)
        typedef typename ops::laneMask laneMask;

        //- Contacts per block
        static constexpr int width = Width;

        //- The gathered state of the block's contacts (components x, y, z)
        struct input
        {
            //- x_i - x_j [m]
            lanes dx[3];
            //- v_i - v_j [m/s]
            lanes vr[3];
            //- Angular velocities of i and j [rad/s]
            lanes wI[3], wJ[3];
            //- Tangential springs [m]
            lanes xi[3];
            //- Radii, R_i + R_j, R*, m* [m], [kg]
            lanes RI, RJ, RSum, Rstar, mstar;
            //- The material pairs' Y*, G*, Hertz damping factors, friction,
            //  cohesion energy density (of the pair's bond while intact)
            lanes Y, G, dampN, dampT, mu, chi;
            //- Lanes with an SJKR pull (all set for sjkr)
            laneMask cohesive;
        };

        //- The gathered state of a block of grain-wall contacts
        struct wallInput
        {
            //- Wall normals (into the grain) [-]
            lanes n[3];
            //- Distance of the centre to the wall point along n [m]
            lanes distance;
            //- v_i - v_wall [m/s]
            lanes vr[3];
            //- Angular velocity of i [rad/s]
            lanes wI[3];
            //- Tangential springs [m]
            lanes xi[3];
            //- Radius and mass of i [m], [kg]
            lanes R, m;
            //- As input
            lanes Y, G, dampN, dampT, mu, chi;
            laneMask cohesive;
        };

        //- The results of the block's contacts
        struct output
        {
            //- Force on i (on j: its negative) [N]
            lanes F[3];
            //- Torques on i and j [N m]
            lanes TI[3], TJ[3];
            //- Updated springs [m]
            lanes xi[3];
            //- Normal overlap d_n (<= 0: open, no force) [m]
            lanes overlap;
        };

        //- Which composed kernels the block evaluates
        template<class Kernel>
        using evaluates = hertzHistoryBlockEvaluates<Kernel>;


private:

    // Private Member Functions

        static inline lanes broadcast(const scalar s)
        {
            return ops::broadcast(s);
        }

        static inline lanes sqrtLanes(const lanes& a)
        {
            return ops::sqrt(a);
        }

        static inline lanes absLanes(const lanes& a)
        {
            return lanes(laneMask(a) & 0x7fffffffffffffffL);
        }

        //- m ? a : b per lane
        static inline lanes select
        (
            const laneMask& m,
            const lanes& a,
            const lanes& b
        )
        {
            return lanes((laneMask(a) & m) | (laneMask(b) & ~m));
        }


        //- The law of the block's contacts from their geometry: unit
        //  normals n, relative velocities vr, the rotation term a = c_I
        //  omega_I + c_J omega_J with c_I, c_J, the clamped overlap dn
        //  (0 in open lanes), R*, m*, the SJKR area A (cohesion); the
        //  same operations in the same order as contactKernel::evaluate
        //  with hertzMindlin, tangentialHistory and sjkr (or none)
        static inline void law
        (
            const lanes n[3],
            const lanes vr[3],
            const lanes a[3],
            const lanes& cI,
            const lanes& cJ,
            const lanes& dn,
            const lanes& Rstar,
            const lanes& mstar,
            const lanes& A,
            const lanes& Y,
            const lanes& G,
            const lanes& dampN,
            const lanes& dampT,
            const lanes& mu,
            const lanes& chi,
            const laneMask& cohesive,
            const lanes xiOld[3],
            const scalar deltaT,
            const bool cohesion,
            const bool tangentialReduce,
            output& out
        )
        {
            const lanes zero = broadcast(0);

            // hertzMindlin::kernel::stiffness
            const lanes sqrtRd = sqrtLanes(Rstar*dn);
            const lanes s = sqrtLanes(mstar*sqrtRd);
            const lanes kn = (broadcast(4.0/3.0)*Y)*sqrtRd;
            const lanes kt = (broadcast(8)*G)*sqrtRd;
            const lanes gn = dampN*s;
            const lanes gt = dampT*s;

            // contactKernel::evaluate
            const lanes vn = vr[0]*n[0] + vr[1]*n[1] + vr[2]*n[2];
            // (The lanes without a pull: 0, as the kernels' return 0)
            const lanes Fcoh =
                cohesion ? select(cohesive, (-chi)*A, zero) : zero;
            const lanes FnContact = kn*dn - gn*vn;
            const lanes Fn = FnContact + Fcoh;
            const lanes FnLimit = tangentialReduce ? Fn : FnContact;

            // tangentialHistory::kernel::apply
            const lanes vt[3] =
            {
                (vr[0] - vn*n[0]) - (a[1]*n[2] - a[2]*n[1]),
                (vr[1] - vn*n[1]) - (a[2]*n[0] - a[0]*n[2]),
                (vr[2] - vn*n[2]) - (a[0]*n[1] - a[1]*n[0])
            };
            const lanes dt = broadcast(deltaT);
            lanes xi[3] =
            {
                xiOld[0] + vt[0]*dt,
                xiOld[1] + vt[1]*dt,
                xiOld[2] + vt[2]*dt
            };
            const lanes xin = xi[0]*n[0] + xi[1]*n[1] + xi[2]*n[2];
            for (int c = 0; c < 3; ++c)
            {
                xi[c] = xi[c] - xin*n[c];
            }
            const lanes xiMagSqr = xi[0]*xi[0] + xi[1]*xi[1] + xi[2]*xi[2];
            const lanes FtFriction = mu*absLanes(FnLimit);
            const laneMask sliding =
                (kt*kt)*xiMagSqr > FtFriction*FtFriction;
            const lanes minusKt = -kt;
            lanes Ft[3] = {minusKt*xi[0], minusKt*xi[1], minusKt*xi[2]};

            if (ops::any(sliding))
            {
                // Sliding lanes: xiMagSqr > 0 and kt > 0 (their test), the
                // other lanes' divisor 1
                const lanes den =
                    select(sliding, kt*sqrtLanes(xiMagSqr), broadcast(1));
                const lanes ratio = FtFriction/den;
                for (int c = 0; c < 3; ++c)
                {
                    const lanes FtSticking = Ft[c] - gt*vt[c];
                    Ft[c] = select(sliding, Ft[c]*ratio, FtSticking);
                    xi[c] = select(sliding, xi[c]*ratio, xi[c]);
                }
            }
            else
            {
                for (int c = 0; c < 3; ++c)
                {
                    Ft[c] = Ft[c] - gt*vt[c];
                }
            }

            const lanes enXFt[3] =
            {
                n[1]*Ft[2] - n[2]*Ft[1],
                n[2]*Ft[0] - n[0]*Ft[2],
                n[0]*Ft[1] - n[1]*Ft[0]
            };

            for (int c = 0; c < 3; ++c)
            {
                out.F[c] = Fn*n[c] + Ft[c];
                out.TI[c] = zero - cI*enXFt[c];
                out.TJ[c] = zero - cJ*enXFt[c];
                out.xi[c] = xi[c];
            }
        }


public:

    // Static Member Functions

        //- Evaluate the block. cohesion: sjkr (else no cohesion);
        //  tangentialReduce: friction capped by the total normal force.
        //  Width 4: to be inlined into a function of target "avx2" only.
        inline static void evaluate
        (
            const input& in,
            const scalar deltaT,
            const bool cohesion,
            const bool tangentialReduce,
            output& out
        )
        {
            const lanes zero = broadcast(0);

            // contactGeometry::particleParticle
            const lanes r2 =
                in.dx[0]*in.dx[0] + in.dx[1]*in.dx[1] + in.dx[2]*in.dx[2];
            const lanes r = sqrtLanes(r2);
            const lanes invR = broadcast(1)/(r + broadcast(VSMALL));
            const lanes n[3] = {invR*in.dx[0], invR*in.dx[1], invR*in.dx[2]};
            const lanes overlap = in.RSum - r;
            out.overlap = overlap;
            // Open lanes: the roots of 0, no force (the caller skips them)
            const laneMask closed = overlap > zero;
            const lanes dn = select(closed, overlap, zero);

            // sjkr::contactArea(g)
            const lanes A =
                cohesion
              ? ((((broadcast(-0.25*constant::mathematical::pi)
               *((r - in.RI) - in.RJ))
               *((r + in.RI) - in.RJ))
               *((r - in.RI) + in.RJ))
               *((r + in.RI) + in.RJ))
               *(invR*invR)
              : zero;

            // tangentialHistory::kernel::apply: the contact point's arms
            const lanes half = broadcast(0.5);
            const lanes cI = in.RI - half*dn;
            const lanes cJ = in.RJ - half*dn;
            const lanes a[3] =
            {
                cI*in.wI[0] + cJ*in.wJ[0],
                cI*in.wI[1] + cJ*in.wJ[1],
                cI*in.wI[2] + cJ*in.wJ[2]
            };

            law
            (
                n, in.vr, a, cI, cJ, dn, in.Rstar, in.mstar, A,
                in.Y, in.G, in.dampN, in.dampT, in.mu, in.chi, in.cohesive,
                in.xi, deltaT, cohesion, tangentialReduce, out
            );
        }

        //- Evaluate a block of grain-wall contacts (contactGeometry::
        //  particleWall: R* = R_i, m* = m_i, omega_J = 0, c_J = 0; the
        //  SJKR area of a wall pi (R_i^2 - r^2)). Width 4: to be inlined
        //  into a function of target "avx2" only.
        inline static void evaluateWall
        (
            const wallInput& in,
            const scalar deltaT,
            const bool cohesion,
            const bool tangentialReduce,
            output& out
        )
        {
            const lanes zero = broadcast(0);
            const lanes overlap = in.R - in.distance;
            out.overlap = overlap;
            const laneMask closed = overlap > zero;
            const lanes dn = select(closed, overlap, zero);

            // sjkr::wallContactArea
            const lanes A =
                cohesion
              ? broadcast(constant::mathematical::pi)
               *(in.R*in.R - in.distance*in.distance)
              : zero;

            // c_J omega_J of a wall: 0 times 0, added as the kernel does
            const lanes half = broadcast(0.5);
            const lanes cI = in.R - half*dn;
            const lanes a[3] =
            {
                cI*in.wI[0] + zero,
                cI*in.wI[1] + zero,
                cI*in.wI[2] + zero
            };

            law
            (
                in.n, in.vr, a, cI, zero, dn, in.R, in.m, A,
                in.Y, in.G, in.dampN, in.dampT, in.mu, in.chi, in.cohesive,
                in.xi, deltaT, cohesion, tangentialReduce, out
            );
        }
};


#if defined(__GNUC__) && !defined(__clang__)
    #pragma GCC diagnostic pop
#endif


//- Two contacts at a time (SSE2): every x86-64 processor
typedef hertzHistoryBlockLanes<2> hertzHistoryBlock;

#if defined(HERTZHISTORYBLOCK_AVX2)
//- Four contacts at a time (AVX2): where the processor has it
typedef hertzHistoryBlockLanes<4> hertzHistoryBlockAvx2;
#endif


//- The kernels of hertzMindlin + history + sjkr / none + no rolling
template<>
struct hertzHistoryBlockEvaluates
<
    contactKernel
    <
        contactModels::hertzMindlin::kernel,
        tangentialModels::tangentialHistory::kernel,
        cohesionModels::sjkrKernel<cohesionModels::sjkr>,
        rollingResistanceModels::noRollingResistance::kernel
    >
>
:
    public hertzHistoryBlockPull<true, true>
{
    //- kernelBase's separate() (checked at compile time)
    static constexpr bool separateIsNoOpUnbonded =
        hertzHistorySeparateIsKernelBase
        <
            cohesionModels::sjkrKernel<cohesionModels::sjkr>
        >::value;
};

template<>
struct hertzHistoryBlockEvaluates
<
    contactKernel
    <
        contactModels::hertzMindlin::kernel,
        tangentialModels::tangentialHistory::kernel,
        cohesionModels::noCohesion::kernel,
        rollingResistanceModels::noRollingResistance::kernel
    >
>
:
    public hertzHistoryBlockPull<true, false>
{
    //- kernelBase's separate() (checked at compile time)
    static constexpr bool separateIsNoOpUnbonded =
        hertzHistorySeparateIsKernelBase
        <
            cohesionModels::noCohesion::kernel
        >::value;
};

//- cementedBond (cementedBond.H): the bond's SJKR pull while intact, else
//  the healed SJKR pull or none (healed sjkr2: not in blocks)
template<>
struct hertzHistoryBlockEvaluates
<
    contactKernel
    <
        contactModels::hertzMindlin::kernel,
        tangentialModels::tangentialHistory::kernel,
        cohesionModels::cementedBond::kernel,
        rollingResistanceModels::noRollingResistance::kernel
    >
>
{
    typedef cohesionModels::cementedBond::healedCohesionType healedType;
    static constexpr bool value = true;
    static constexpr bool cohesion = true;
    static constexpr bool bonds = true;
    //- cementedBond::kernel::separate breaks an intact bond only (unit
    //  test hertzHistoryBlock.separateOfAnUnbondedContactIsANoOp)
    static constexpr bool separateIsNoOpUnbonded = true;
    static bool available(const cohesionModels::cementedBond::kernel& k)
    {
        return k.healed != healedType::sjkr2;
    }
    static scalar pull
    (
        const cohesionModels::cementedBond::kernel& k,
        const contactPairCoefficients& c,
        const contactHistory& h,
        bool& cohesive
    )
    {
        if (h.bond == contactHistory::bondState::intact)
        {
            cohesive = true;
            return h.bondCohesionEnergyDensity;
        }
        cohesive = k.healed == healedType::sjkr;
        return cohesive ? c.cohesionEnergyDensity : 0;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
