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
    The lane operations of hertzHistoryLanes that demCloud's contact blocks
    gather and scatter with (gather3, gather3Difference, gather4, load,
    lane<L>, all; hertzHistoryLaneVectors' addTo, subtractFrom, store,
    distanceSqr) against the same doubles taken and summed one at a time:
    random rows of doubles (signed, -0 among them) at random places of an
    array, both widths (4: compiled for "avx2" as demCloud's blocks, where
    the processor has it). Bit for bit: they only move doubles or do the
    one operation per component that the one-at-a-time code does.

\*---------------------------------------------------------------------------*/

#include "hertzHistoryBlock.H"

#undef Log
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>

// The four-lane vectors pass between the inlined functions of the AVX2
// check (flatten): GCC's ABI note does not apply
#if defined(__GNUC__) && !defined(__clang__)
    #pragma GCC diagnostic ignored "-Wpsabi"
#endif

using namespace Foam;

namespace
{

//- The bits of a double (-0 is not +0)
std::uint64_t bits(const scalar s)
{
    std::uint64_t b;
    std::memcpy(&b, &s, sizeof(b));
    return b;
}


//- Every operation once on the rows starting at a[o[l]], b[o[l]] (l <
//  Width): the number of doubles that differ from the one-at-a-time ones
template<int Width>
inline int checkLanes
(
    const scalar* a,
    const scalar* b,
    const int o[Width],
    scalar* sums,
    scalar* sumsRef
)
{
    typedef hertzHistoryLanes<Width> ops;
    typedef typename ops::lanes lanes;
    int nBad = 0;
    const auto expect = [&nBad](const scalar x, const scalar ref)
    {
        nBad += (bits(x) != bits(ref));
    };

    lanes r3[3], d3[3], r4[4];
    ops::gather3([&](int l){ return a + o[l]; }, r3);
    ops::gather3Difference
    (
        [&](int l){ return a + o[l]; }, [&](int l){ return b + o[l]; }, d3
    );
    ops::gather4([&](int l){ return a + o[l]; }, r4);
    const lanes ld = ops::load(a + o[0]);
    for (int l = 0; l < Width; ++l)
    {
        for (int c = 0; c < 3; ++c)
        {
            expect(r3[c][l], a[o[l] + c]);
            expect(d3[c][l], a[o[l] + c] - b[o[l] + c]);
        }
        for (int c = 0; c < 4; ++c)
        {
            expect(r4[c][l], a[o[l] + c]);
        }
        expect(ld[l], a[o[0] + l]);
    }

    // Lane L's 3-vector of r3 added to, subtracted from and stored into
    // the sums (rows 3 L .. 3 L + 2 and 3 (L + Width) ...)
    hertzHistoryLaneLoop<0, Width>::run
    (
        [&](const auto lc)
        {
            constexpr int L = decltype(lc)::value;
            const auto v = ops::template lane<L>(r3);
            ops::addTo(sums + 3*L, v);
            ops::subtractFrom(sums + 3*(L + Width), v);
            ops::store(sums + 3*(L + 2*Width), v);
            for (int c = 0; c < 3; ++c)
            {
                sumsRef[3*L + c] += r3[c][L];
                sumsRef[3*(L + Width) + c] -= r3[c][L];
                sumsRef[3*(L + 2*Width) + c] = r3[c][L];
            }
        }
    );

    // |a - b|^2 as Foam::magSqr sums it
    const scalar* pa = a + o[0];
    const scalar* pb = b + o[0];
    expect
    (
        ops::distanceSqr(pa, pb),
        magSqr(vector(pa[0], pa[1], pa[2]) - vector(pb[0], pb[1], pb[2]))
    );

    // all: every lane's mask set
    const lanes zero = ops::broadcast(0);
    bool allPositive = true;
    for (int l = 0; l < Width; ++l)
    {
        allPositive = allPositive && r3[0][l] > 0;
    }
    nBad += (ops::all(r3[0] > zero) != allPositive);
    return nBad;
}


int checkLanes2
(
    const scalar* a, const scalar* b, const int o[2], scalar* s, scalar* sr
)
{
    return checkLanes<2>(a, b, o, s, sr);
}


#if defined(HERTZHISTORYBLOCK_AVX2)
//- Width 4 compiled for AVX2 as demCloud's contactBlocksAvx2
__attribute__((target("avx2"), flatten))
int checkLanes4
(
    const scalar* a, const scalar* b, const int o[4], scalar* s, scalar* sr
)
{
    return checkLanes<4>(a, b, o, s, sr);
}
#endif


//- 2,000 random placements of Width rows in arrays of 64 doubles
template<int Width, class Check>
void checkWidth(const Check& check)
{
    std::mt19937_64 gen(5 + Width);
    std::uniform_real_distribution<scalar> u(-1, 1);
    std::uniform_int_distribution<int> place(0, 60);
    std::vector<scalar> a(64), b(64);
    int nBad = 0;
    int nAllPositive = 0;
    for (int trial = 0; trial < 2000; ++trial)
    {
        for (int k = 0; k < 64; ++k)
        {
            // Some -0 and some equal pairs (a - b = +0)
            a[k] = (k % 17 == 0) ? -0.0 : u(gen);
            b[k] = (k % 13 == 0) ? a[k] : u(gen);
        }
        int o[Width];
        for (int l = 0; l < Width; ++l)
        {
            o[l] = place(gen);
        }
        if (trial % 4 == 0)
        {
            for (int l = 0; l < Width; ++l)
            {
                a[o[l]] = 0.5 + 0.5*std::abs(u(gen));
            }
        }
        bool allPositive = true;
        for (int l = 0; l < Width; ++l)
        {
            allPositive = allPositive && a[o[l]] > 0;
        }
        nAllPositive += allPositive;
        std::vector<scalar> sums(9*Width), sumsRef(9*Width);
        for (int k = 0; k < 9*Width; ++k)
        {
            sums[k] = sumsRef[k] = u(gen);
        }
        nBad += check(a.data(), b.data(), o, sums.data(), sumsRef.data());
        for (int k = 0; k < 9*Width; ++k)
        {
            nBad += (bits(sums[k]) != bits(sumsRef[k]));
        }
    }
    EXPECT_EQ(nBad, 0) << "width " << Width;
    // all() saw both outcomes
    EXPECT_GT(nAllPositive, 400);
    EXPECT_LT(nAllPositive, 1900);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// Shown to fail: with lane<1> and lane<2> of the four-lane block swapped,
// with the third row of the four-lane transpose taken from the low halves
// (0x20 for 0x31), and with subtractFrom adding (checked).
// Running time: < 0.1 s.
TEST(hertzHistoryLanes, sameDoublesAsOneAtATime)
{
    checkWidth<2>(checkLanes2);
    #if defined(HERTZHISTORYBLOCK_AVX2)
    if (__builtin_cpu_supports("avx2"))
    {
        checkWidth<4>(checkLanes4);
    }
    else
    {
        std::cout << "no AVX2: the four-lane operations not tested"
            << std::endl;
    }
    #endif
}


// ************************************************************************* //
