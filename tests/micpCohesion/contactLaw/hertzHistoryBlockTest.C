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
    hertzHistoryBlockLanes (the law two contacts at a time, SSE2, and four
    at a time, AVX2, where the processor has it) against the composed
    kernel it stands for (contactKernel::evaluate with hertzMindlin,
    history, sjkr, no cohesion or cementedBond (half the pairs bonded),
    no rolling), on 4,000 random grain pairs
    of Ottawa 20/30 sizes with random overlaps, velocities, spins and
    springs (sticking and sliding, a few pairs just apart): the forces,
    torques and springs must be the same bit for bit (each lane is the
    same operations in the same order), with tangentialReduce off and on,
    for both widths: so the AVX2 path gives the SSE2 path's doubles. The
    test fails with the four-lane block compiled for "avx2,fma" (GCC's
    contraction into fused multiply-adds; -DEFADEMFOAM_TEST_FMA).
    The grain-wall block (evaluateWall) the same way against the kernel
    with contactGeometry::particleWall (4,000 random contacts with moving
    walls, the wall SJKR area pi (R^2 - r^2)); it fails with that area
    written (R - r)(R + r), the same number but for round-off (checked).
    The reference is the composed kernel, whose physics the other tests of
    this program check against LIGGGHTS and analytic cases.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"
#include "hertzHistoryBlock.H"

// The four-lane vectors pass between inline functions inlined into the
// AVX2 evaluateBlock (flatten): GCC's ABI note does not apply
#if defined(__GNUC__) && !defined(__clang__)
    #pragma GCC diagnostic ignored "-Wpsabi"
#endif

#undef Log
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <type_traits>
#include <vector>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- One random grain pair: positions, velocities, spins, spring
struct randomPair
{
    vector xI, xJ, vI, vJ, wI, wJ, xi;
    scalar RI, RJ, mI, mJ;
};

randomPair makePair(std::mt19937& gen)
{
    std::uniform_real_distribution<scalar> u(-1, 1);
    std::uniform_real_distribution<scalar> radius(0.3e-3, 0.425e-3);
    // Overlaps 1e-8 - 1e-5 m, and 5 % of the pairs just apart (-1e-8 m)
    std::uniform_real_distribution<scalar> logOverlap(-8, -5);
    std::uniform_real_distribution<scalar> p01(0, 1);

    randomPair p;
    p.RI = radius(gen);
    p.RJ = radius(gen);
    p.mI = sphereMass(p.RI);
    p.mJ = sphereMass(p.RJ);
    vector e(u(gen), u(gen), u(gen));
    e /= mag(e);
    const scalar dn =
        p01(gen) < 0.05 ? -1e-8 : std::pow(10.0, logOverlap(gen));
    p.xJ = 1e-3*vector(u(gen), u(gen), u(gen));
    p.xI = p.xJ + (p.RI + p.RJ - dn)*e;
    p.vI = 1e-2*vector(u(gen), u(gen), u(gen));
    p.vJ = 1e-2*vector(u(gen), u(gen), u(gen));
    p.wI = 10*vector(u(gen), u(gen), u(gen));
    p.wJ = 10*vector(u(gen), u(gen), u(gen));
    // Springs up to 3e-6 m: both sticking and sliding contacts
    p.xi = 3e-6*p01(gen)*vector(u(gen), u(gen), u(gen));
    return p;
}


//- The block evaluation of width 2 (SSE2, the baseline)
void evaluateBlock
(
    const hertzHistoryBlock::input& in,
    const scalar dt,
    const bool cohesion,
    const bool reduce,
    hertzHistoryBlock::output& out
)
{
    hertzHistoryBlock::evaluate(in, dt, cohesion, reduce, out);
}


#if defined(HERTZHISTORYBLOCK_AVX2)
//- The block evaluation of width 4, compiled for AVX2 as demCloud's
//  contactBlocksAvx2 (target "avx2", everything inlined). Built with
//  EFADEMFOAM_TEST_FMA defined, it is compiled for "avx2,fma" (GCC then
//  contracts a*b + c into fused multiply-adds): the test must fail then
#if defined(EFADEMFOAM_TEST_FMA)
__attribute__((target("avx2,fma"), flatten))
#else
__attribute__((target("avx2"), flatten))
#endif
void evaluateBlock
(
    const hertzHistoryBlockAvx2::input& in,
    const scalar dt,
    const bool cohesion,
    const bool reduce,
    hertzHistoryBlockAvx2::output& out
)
{
    hertzHistoryBlockAvx2::evaluate(in, dt, cohesion, reduce, out);
}
#endif


//- The grain-wall block of width 2
void evaluateWallBlock
(
    const hertzHistoryBlock::wallInput& in,
    const scalar dt,
    const bool cohesion,
    const bool reduce,
    hertzHistoryBlock::output& out
)
{
    hertzHistoryBlock::evaluateWall(in, dt, cohesion, reduce, out);
}


#if defined(HERTZHISTORYBLOCK_AVX2)
//- The grain-wall block of width 4, as demCloud's wallBlocksAvx2
#if defined(EFADEMFOAM_TEST_FMA)
__attribute__((target("avx2,fma"), flatten))
#else
__attribute__((target("avx2"), flatten))
#endif
void evaluateWallBlock
(
    const hertzHistoryBlockAvx2::wallInput& in,
    const scalar dt,
    const bool cohesion,
    const bool reduce,
    hertzHistoryBlockAvx2::output& out
)
{
    hertzHistoryBlockAvx2::evaluateWall(in, dt, cohesion, reduce, out);
}
#endif


//- The law's dictionary (the test's materials)
dictionary lawDict
(
    const std::string& cohesionModel,
    const bool reduce,
    const std::string& healed
)
{
    return makeDict
    (
        lawText
        (
            "contactModel hertzMindlin; cohesionModel " + cohesionModel
          + "; rollingResistanceModel none; tangentialReduce "
          + (reduce ? "true;" : "false;")
          + " cementedBondCoeffs { meanTensileForce 4.8e-4;"
            " distribution lognormal; coefficientOfVariation 0.5;"
            " seed 7; healedCohesion " + healed + "; }",
            0.5, 0.5, 0, 9500
        )
    );
}


//- The grain-wall block against the composed kernel with the geometry of
//  contactGeometry::particleWall, as compareWithKernel: a wall moving at
//  a random velocity, its point and normal as demWalls::near gives them
template<int Width>
void compareWallWithKernel
(
    const std::string& cohesionModel,
    const bool reduce,
    const std::string& healed = "none"
)
{
    typedef hertzHistoryBlockLanes<Width> block;
    typedef typename block::ops ops;

    const contactLaw law(lawDict(cohesionModel, reduce, healed));
    const label sand = law.materials().index("sand");
    const contactPairCoefficients& c = law.pair(sand, sand);
    const scalar dt = 1e-6;

    std::mt19937 gen(23);
    label nSliding = 0, nOpen = 0, nChecked = 0;

    law.visit
    (
        [&](const auto& kernel)
        {
            typedef typename std::decay<decltype(kernel)>::type kernelType;
            typedef hertzHistoryBlockEvaluates<kernelType> blockLaw;
            ASSERT_TRUE(blockLaw::value);
            const bool cohesion = blockLaw::cohesion;
            const bool bonds = cohesionModel == "cementedBond";

            for (label b = 0; b < 4000/Width; ++b)
            {
                // A random pair's grain i against a wall through the
                // contact point of its partner's surface: normal e,
                // overlap d_n (5 % just apart)
                randomPair p[Width];
                vector wp[Width], wn[Width], vw[Width];
                contactGeometry g[Width];
                contactHistory h0[Width];
                for (label l = 0; l < Width; ++l)
                {
                    p[l] = makePair(gen);
                    wn[l] = p[l].xI - p[l].xJ;
                    wn[l] /= mag(wn[l]);
                    const scalar dn =
                        p[l].RI + p[l].RJ - mag(p[l].xI - p[l].xJ);
                    wp[l] = p[l].xI - (p[l].RI - dn)*wn[l];
                    vw[l] = p[l].vJ;
                    g[l] = contactGeometry::particleWall
                    (
                        p[l].xI, p[l].RI, p[l].vI, p[l].wI, p[l].mI,
                        wp[l], wn[l], vw[l]
                    );
                    h0[l].shearDisplacement = p[l].xi;
                    if (bonds && gen() % 2)
                    {
                        h0[l].bond = contactHistory::bondState::intact;
                        h0[l].bondCohesionEnergyDensity =
                            1e4*(1 + 9*scalar(gen() % 1000)/1000);
                    }
                }

                typename block::wallInput in;
                for (direction d = 0; d < 3; ++d)
                {
                    in.n[d] = ops::gather([&](label l){ return wn[l][d]; });
                    in.vr[d] = ops::gather
                    (
                        [&](label l){ return g[l].relativeVelocity[d]; }
                    );
                    in.wI[d] = ops::gather([&](label l){ return p[l].wI[d]; });
                    in.xi[d] = ops::gather([&](label l){ return p[l].xi[d]; });
                }
                in.distance =
                    ops::gather([&](label l){ return g[l].distance; });
                in.R = ops::gather([&](label l){ return p[l].RI; });
                in.m = ops::gather([&](label l){ return p[l].mI; });
                in.Y = ops::broadcast(c.effectiveYoungsModulus);
                in.G = ops::broadcast(c.effectiveShearModulus);
                in.dampN = ops::broadcast(c.hertzNormalDamping);
                in.dampT = ops::broadcast(c.hertzTangentialDamping);
                in.mu = ops::broadcast(c.friction);
                bool coh[Width];
                in.chi = ops::gather
                (
                    [&](label l)
                    {
                        return blockLaw::pull
                        (
                            kernel.cohesion(), c, h0[l], coh[l]
                        );
                    }
                );
                in.cohesive = ops::gatherMask([&](label l){ return coh[l]; });

                typename block::output out;
                evaluateWallBlock(in, dt, cohesion, reduce, out);

                for (label l = 0; l < Width; ++l)
                {
                    contactHistory h(h0[l]);
                    contactForce f;
                    kernel.evaluate(c, g[l], dt, h, f);

                    ASSERT_EQ(out.overlap[l], g[l].overlap);
                    if (!(g[l].overlap > 0))
                    {
                        ++nOpen;
                        ASSERT_EQ(h.shearDisplacement, vector::zero);
                        continue;
                    }
                    nSliding += f.sliding;
                    ++nChecked;
                    for (direction d = 0; d < 3; ++d)
                    {
                        ASSERT_EQ(out.F[d][l], f.force[d])
                            << "wall, width " << Width << " contact "
                            << Width*b + l << " component " << label(d);
                        ASSERT_EQ(out.TI[d][l], f.torqueI[d]);
                        ASSERT_EQ(out.xi[d][l], h.shearDisplacement[d]);
                    }
                }
            }
        }
    );

    EXPECT_GT(nSliding, 100);
    EXPECT_GT(nChecked - nSliding, 100);
    EXPECT_GT(nOpen, 20);
}


template<int Width>
void compareWithKernel
(
    const std::string& cohesionModel,
    const bool reduce,
    const std::string& healed = "none"
)
{
    typedef hertzHistoryBlockLanes<Width> block;
    typedef typename block::ops ops;

    const contactLaw law(lawDict(cohesionModel, reduce, healed));
    const label sand = law.materials().index("sand");
    const contactPairCoefficients& c = law.pair(sand, sand);
    const scalar dt = 1e-6;

    std::mt19937 gen(17);
    label nSliding = 0, nOpen = 0, nChecked = 0;

    law.visit
    (
        [&](const auto& kernel)
        {
            typedef typename std::decay<decltype(kernel)>::type kernelType;
            typedef hertzHistoryBlockEvaluates<kernelType> blockLaw;
            ASSERT_TRUE(blockLaw::value);
            const bool cohesion = blockLaw::cohesion;
            ASSERT_EQ(cohesion, cohesionModel != "none");
            const bool bonds = cohesionModel == "cementedBond";

            // 4,000 pairs whatever the width
            for (label b = 0; b < 4000/Width; ++b)
            {
                randomPair p[Width];
                // cementedBond: half the pairs bonded, chi 1e4 - 1e5 J/m^3
                contactHistory h0[Width];
                for (label l = 0; l < Width; ++l)
                {
                    p[l] = makePair(gen);
                    h0[l].shearDisplacement = p[l].xi;
                    if (bonds && gen() % 2)
                    {
                        h0[l].bond = contactHistory::bondState::intact;
                        h0[l].bondCohesionEnergyDensity =
                            1e4*(1 + 9*scalar(gen() % 1000)/1000);
                    }
                }

                typename block::input in;
                for (direction d = 0; d < 3; ++d)
                {
                    in.dx[d] =
                        ops::gather([&](label l){ return p[l].xI[d]; })
                      - ops::gather([&](label l){ return p[l].xJ[d]; });
                    in.vr[d] =
                        ops::gather([&](label l){ return p[l].vI[d]; })
                      - ops::gather([&](label l){ return p[l].vJ[d]; });
                    in.wI[d] = ops::gather([&](label l){ return p[l].wI[d]; });
                    in.wJ[d] = ops::gather([&](label l){ return p[l].wJ[d]; });
                    in.xi[d] = ops::gather([&](label l){ return p[l].xi[d]; });
                }
                scalar Rstar[Width], mstar[Width];
                for (label l = 0; l < Width; ++l)
                {
                    // As demCloud::makePairConstants
                    Rstar[l] = p[l].RI*p[l].RJ/(p[l].RI + p[l].RJ);
                    mstar[l] = p[l].mI*p[l].mJ/(p[l].mI + p[l].mJ);
                }
                in.RI = ops::gather([&](label l){ return p[l].RI; });
                in.RJ = ops::gather([&](label l){ return p[l].RJ; });
                in.RSum =
                    ops::gather([&](label l){ return p[l].RI + p[l].RJ; });
                in.Rstar = ops::gather([&](label l){ return Rstar[l]; });
                in.mstar = ops::gather([&](label l){ return mstar[l]; });
                in.Y = ops::broadcast(c.effectiveYoungsModulus);
                in.G = ops::broadcast(c.effectiveShearModulus);
                in.dampN = ops::broadcast(c.hertzNormalDamping);
                in.dampT = ops::broadcast(c.hertzTangentialDamping);
                in.mu = ops::broadcast(c.friction);
                bool coh[Width];
                in.chi = ops::gather
                (
                    [&](label l)
                    {
                        return blockLaw::pull
                        (
                            kernel.cohesion(), c, h0[l], coh[l]
                        );
                    }
                );
                in.cohesive = ops::gatherMask([&](label l){ return coh[l]; });

                typename block::output out;
                evaluateBlock(in, dt, cohesion, reduce, out);

                for (label l = 0; l < Width; ++l)
                {
                    const vector dx(p[l].xI - p[l].xJ);
                    const contactGeometry g
                    (
                        contactGeometry::particleParticle
                        (
                            dx, std::sqrt(magSqr(dx)), p[l].RI, p[l].RJ,
                            p[l].RI + p[l].RJ, Rstar[l], mstar[l],
                            p[l].vI, p[l].vJ, p[l].wI, p[l].wJ
                        )
                    );
                    contactHistory h(h0[l]);
                    contactForce f;
                    kernel.evaluate(c, g, dt, h, f);

                    ASSERT_EQ(out.overlap[l], g.overlap);
                    if (!(g.overlap > 0))
                    {
                        // Open: the caller clears the springs (as here)
                        ++nOpen;
                        ASSERT_EQ(h.shearDisplacement, vector::zero);
                        continue;
                    }
                    nSliding += f.sliding;
                    ++nChecked;
                    for (direction d = 0; d < 3; ++d)
                    {
                        ASSERT_EQ(out.F[d][l], f.force[d])
                            << "width " << Width << " pair "
                            << Width*b + l << " component " << label(d);
                        ASSERT_EQ(out.TI[d][l], f.torqueI[d]);
                        ASSERT_EQ(out.TJ[d][l], f.torqueJ[d]);
                        ASSERT_EQ(out.xi[d][l], h.shearDisplacement[d]);
                    }
                }
            }
        }
    );

    // Both branches of the Coulomb test and open pairs were exercised
    EXPECT_GT(nSliding, 100);
    EXPECT_GT(nChecked - nSliding, 100);
    EXPECT_GT(nOpen, 20);
}


//- Width 2 always; width 4 where the processor has AVX2 (else skipped:
//  demCloud then runs width 2)
void compareBothWidths
(
    const std::string& cohesionModel,
    const bool reduce,
    const std::string& healed = "none"
)
{
    compareWithKernel<2>(cohesionModel, reduce, healed);
    compareWallWithKernel<2>(cohesionModel, reduce, healed);
    #if defined(HERTZHISTORYBLOCK_AVX2)
    if (__builtin_cpu_supports("avx2"))
    {
        compareWithKernel<4>(cohesionModel, reduce, healed);
        compareWallWithKernel<4>(cohesionModel, reduce, healed);
    }
    else
    {
        std::cout << "no AVX2: the four-lane block not tested" << std::endl;
    }
    #endif
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(hertzHistoryBlock, sameBitsAsComposedKernelSjkr)
{
    compareBothWidths("sjkr", false);
}


TEST(hertzHistoryBlock, sameBitsAsComposedKernelSjkrTangentialReduce)
{
    compareBothWidths("sjkr", true);
}


TEST(hertzHistoryBlock, sameBitsAsComposedKernelNoCohesion)
{
    compareBothWidths("none", false);
}


TEST(hertzHistoryBlock, sameBitsAsComposedKernelCementedBond)
{
    // Half the pairs bonded (the bond's chi), the others healed by SJKR
    // (the material's chi) or without a pull
    compareBothWidths("cementedBond", false, "sjkr");
    compareBothWidths("cementedBond", false, "none");
}


// demCloud's block loop does not call separate() for a list pair without
// an intact bond that is apart (hertzHistoryBlockEvaluates::
// separateIsNoOpUnbonded, asserted there): every block law's separate()
// leaves such a history as it is, every member bit for bit (random
// nonzero members, bond none and broken). Shown to fail with
// cementedBond::kernel::separate clearing the bond energy density of a
// broken bond too (checked).
// Running time: < 0.1 s.
TEST(hertzHistoryBlock, separateOfAnUnbondedContactIsANoOp)
{
    const auto bitsOf = [](const contactHistory& h)
    {
        const scalar s[16] =
        {
            h.shearDisplacement.x(), h.shearDisplacement.y(),
            h.shearDisplacement.z(),
            h.rollingTorque.x(), h.rollingTorque.y(), h.rollingTorque.z(),
            h.bondCohesionEnergyDensity,
            h.bondShearForce.x(), h.bondShearForce.y(), h.bondShearForce.z(),
            h.bondBendingMoment.x(), h.bondBendingMoment.y(),
            h.bondBendingMoment.z(),
            h.bondNormalForce, h.bondTwistingMoment,
            scalar(label(h.bond))
        };
        std::vector<unsigned char> b(sizeof(s));
        std::memcpy(b.data(), s, sizeof(s));
        return b;
    };

    std::mt19937 gen(31);
    std::uniform_real_distribution<scalar> u(-1, 1);
    label nChecked = 0;
    for
    (
        const auto& model
      : std::vector<std::pair<std::string, std::string>>
        {
            {"sjkr", "none"}, {"none", "none"},
            {"cementedBond", "sjkr"}, {"cementedBond", "none"}
        }
    )
    {
        const contactLaw law(lawDict(model.first, false, model.second));
        law.visit
        (
            [&](const auto& kernel)
            {
                typedef typename std::decay<decltype(kernel)>::type kType;
                typedef hertzHistoryBlockEvaluates<kType> blockLaw;
                ASSERT_TRUE(blockLaw::value) << model.first;
                EXPECT_TRUE(blockLaw::separateIsNoOpUnbonded) << model.first;
                for (label trial = 0; trial < 200; ++trial)
                {
                    contactHistory h;
                    h.shearDisplacement = vector(u(gen), u(gen), u(gen));
                    h.rollingTorque = vector(u(gen), u(gen), u(gen));
                    h.bondCohesionEnergyDensity = 1e4*(1 + u(gen));
                    h.bondShearForce = vector(u(gen), u(gen), u(gen));
                    h.bondBendingMoment = vector(u(gen), u(gen), u(gen));
                    h.bondNormalForce = u(gen);
                    h.bondTwistingMoment = u(gen);
                    h.bond =
                        trial % 2
                      ? contactHistory::bondState::broken
                      : contactHistory::bondState::none;
                    contactHistory after(h);
                    kernel.cohesion().separate(after);
                    EXPECT_TRUE(bitsOf(after) == bitsOf(h))
                        << model.first << " healed " << model.second
                        << " trial " << trial;
                    ++nChecked;
                }
            }
        );
    }
    EXPECT_EQ(nChecked, 800);
}


// ************************************************************************* //
