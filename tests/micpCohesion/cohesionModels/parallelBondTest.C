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
    Parallel bond (Potyondy & Cundall 2004) through the contact kernel,
    the grains driven kinematically: the beam-theory stiffnesses kn A,
    ks A, kn I, ks J of a bonded pair pulled, sheared, bent and twisted,
    the failure loads sigma_c A, tau_c A, sigma_c I/Rb, tau_c J/Rb and a
    combined tension + bending failure, a rigid rotation leaving the bond
    unloaded, breakage irreversible, and the bond holding across a gap.
    (The same through the DEM cloud and the prescribed-motion grain:
    tests/demCloud/demCloud/parallelBondCloudTest.C.)

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"
#include "parallelBond.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar pi = constant::mathematical::pi;

// The test bond: equal grains R = 0.385 mm (D50 0.77 mm), lambda 0.5,
// kn 1e12 Pa/m, kn/ks 2.5, sigma_c = 1 MPa, tau_c = 2 MPa (different, so
// that a wrong strength in a criterion shows)
const scalar R = 0.385e-3;
const scalar lambda = 0.5;
const scalar kn = 1e12;
const scalar ks = kn/2.5;
const scalar sigmaC = 1e6;
const scalar tauC = 2e6;

const scalar Rb = lambda*R;
const scalar A = pi*Rb*Rb;
const scalar I = pi*pow4(Rb)/4;
const scalar J = pi*pow4(Rb)/2;

std::string bondLaw()
{
    return lawText
    (
        "contactModel hertzMindlin; cohesionModel parallelBond;"
        " parallelBondCoeffs { radiusMultiplier 0.5; normalStiffness 1e12;"
        " stiffnessRatio 2.5; tensileStrength 1e6; shearStrength 2e6; }",
        0.5, 0.5, 0, 0
    );
}

//- Two grains, i at xI moving with (vI, wI), j at the origin with (0, wJ)
struct pairState
{
    vector xI{2*R - 1e-12, 0, 0};
    vector vI{Zero};
    vector wI{Zero};
    vector wJ{Zero};

    contactGeometry geometry() const
    {
        return contactGeometry::particleParticle
        (
            xI, Zero, R, R, vI, Zero, wI, wJ, sphereMass(R), sphereMass(R)
        );
    }
};

//- Cement the pair at its initial (touching) state
void cementPair(const contactLaw& law, pairState& s, contactHistory& h)
{
    const auto& bond =
        dynamic_cast<const cohesionModels::parallelBond&>(law.cohesion());
    ASSERT_TRUE(bond.cement(law.pair(0, 0), s.geometry(), 1, 2, h));
}

//- Drive the pair for nSteps steps of dt (x_I advanced with v_I before
//  each evaluation, as the velocity Verlet drift); stop when the bond
//  breaks. Calls onStep(step, f) after each evaluation with an intact
//  bond. Returns the step at which the bond broke, -1 if it held.
template<class Kernel>
label drive
(
    const Kernel& kernel,
    const contactLaw& law,
    pairState& s,
    contactHistory& h,
    const scalar dt,
    const label nSteps,
    const std::function<void(label, const contactForce&)>& onStep
)
{
    for (label step = 1; step <= nSteps; ++step)
    {
        s.xI += dt*s.vI;
        contactForce f;
        kernel.evaluate(law.pair(0, 0), s.geometry(), dt, h, f);
        if (h.bond != contactHistory::bondState::intact)
        {
            return step;
        }
        onStep(step, f);
    }
    return -1;
}

//- The law of the test bond and a pair cemented at its initial (touching)
//  state, driven through the law's inline kernel
struct bondedPair
{
    const contactLaw law{makeDict(bondLaw())};
    pairState s;
    contactHistory h;

    bondedPair()
    {
        cementPair(law, s, h);
    }

    //- drive (above) with the kernel of the law
    label drive
    (
        const scalar dt,
        const label nSteps,
        const std::function<void(label, const contactForce&)>& onStep =
            [](label, const contactForce&){}
    )
    {
        label broke = -1;
        law.visit
        (
            [&](const auto& kernel)
            {
                broke = ::drive(kernel, law, s, h, dt, nSteps, onStep);
            }
        );
        return broke;
    }
};

} // End anonymous namespace


// Pull: F = kn A delta (P&C 2004 Eq. 11), tensile failure at
// sigma_c A. dt v = 1e-11 m per step, 1e-5 of the failure displacement
// sigma_c/kn = 1e-6 m: the failure load is caught within 1e-5; the
// stiffness of the incremental law is exact for a straight pull (sum of
// the increments), so the tolerances 1e-6 and 1e-4 only absorb
// round-off and the one-step quantisation.
TEST(parallelBond, pullStiffnessAndTensileFailure)
{
    bondedPair b;
    const scalar v = 1e-3, dt = 1e-8;
    b.s.vI = vector(v, 0, 0);

    const vector x0(b.s.xI);
    scalar Fmax = 0;
    const label broke = b.drive
    (
        dt, 200000,
        [&](label step, const contactForce& f)
        {
            const scalar delta = b.s.xI.x() - x0.x();
            Fmax = max(Fmax, -f.force.x());
            if (step == 50000)
            {
                // Half way to failure, the gap open: bond only
                EXPECT_LT(b.s.geometry().overlap, 0);
                EXPECT_NEAR(-f.force.x()/(kn*A*delta), 1, 1e-6);
            }
        }
    );
    ASSERT_GT(broke, 0) << "the bond never broke";
    EXPECT_NEAR(Fmax/(sigmaC*A), 1, 1e-4);
    EXPECT_TRUE(b.h.bond == contactHistory::bondState::broken);
}


// Shear: F = ks A delta, shear failure at tau_c A. The normal turns by
// delta/(2R) < 1.3e-2 rad at failure (delta_f = tau_c/ks = 5e-6 m): the
// component of the bond force along y differs from |F_s| by
// 1 - cos(1.3e-2) < 1e-4, and the stretch delta^2/(4R) adds a tensile
// stress kn delta^2/(4R) < 2e4 Pa, 1 % of sigma_c (no tensile failure).
// Tolerances 1e-3.
TEST(parallelBond, shearStiffnessAndShearFailure)
{
    bondedPair b;
    const scalar v = 1e-3, dt = 1e-8;
    b.s.vI = vector(0, v, 0);

    scalar Fmax = 0;
    const label broke = b.drive
    (
        dt, 1000000,
        [&](label step, const contactForce& f)
        {
            const scalar delta = b.s.xI.y();
            Fmax = max(Fmax, mag(b.h.bondShearForce));
            if (step == 250000)
            {
                EXPECT_NEAR(-f.bondForce.y()/(ks*A*delta), 1, 1e-3);
            }
        }
    );
    ASSERT_GT(broke, 0) << "the bond never broke";
    EXPECT_NEAR(Fmax/(tauC*A), 1, 1e-3);
}


// Bending: omega_i = -omega_j = w e_z with the centres fixed (no shear at
// the contact point of equal grains, no spin about e_n): M_b = kn I theta
// with theta = 2 w t; tensile failure at |M_b| = sigma_c I/Rb. Twisting:
// omega_i = -omega_j = w e_x: M_t = ks J theta, failure at tau_c J/Rb.
// The increments are exact for a constant relative rotation; dtheta per
// step 2e-7 rad against theta_f = 5.2e-3 (bending), 1.3e-2 (twisting):
// tolerances 1e-6 (stiffness) and 1e-4 (failure).
TEST(parallelBond, bendingAndTwistingStiffnessAndFailure)
{
    const scalar w = 10, dt = 1e-8;
    for (const bool bending : {true, false})
    {
        bondedPair b;
        const vector axis(bending ? vector(0, 0, 1) : vector(1, 0, 0));
        b.s.wI = w*axis;
        b.s.wJ = -w*axis;
        const scalar k = bending ? kn*I : ks*J;
        const scalar Mf = bending ? sigmaC*I/Rb : tauC*J/Rb;

        scalar Mmax = 0;
        const label broke = b.drive
        (
            dt, 10000000,
            [&](label step, const contactForce& f)
            {
                const scalar theta = 2*w*step*dt;
                const scalar M = -(f.torqueI & axis);
                Mmax = max(Mmax, M);
                if (step == 10000)
                {
                    EXPECT_NEAR(M/(k*theta), 1, 1e-6)
                        << (bending ? "bending" : "twisting");
                    // Torque on j opposite
                    EXPECT_NEAR((f.torqueJ & axis)/M, 1, 1e-9);
                    // No net force: only the Hertz force of the
                    // 1e-12 m cementation overlap (5e-13 N)
                    EXPECT_LT(mag(f.force), 1e-9*k*theta/R);
                }
            }
        );
        ASSERT_GT(broke, 0) << (bending ? "bending" : "twisting");
        EXPECT_NEAR(Mmax/Mf, 1, 1e-4) << (bending ? "bending" : "twisting");
    }
}


// Tension + bending: pulled to F = 0.5 sigma_c A, then bent; the bond
// breaks when F/A + |M_b| Rb/I = sigma_c, i.e. at M_b = 0.5 sigma_c I/Rb
// (P&C 2004 Eq. 12: the stresses add), half the pure-bending failure
// moment. Tolerance 1e-3 (steps as above).
TEST(parallelBond, combinedTensionAndBendingFailure)
{
    bondedPair b;
    const scalar dt = 1e-8;
    const scalar deltaHalf = 0.5*sigmaC/kn;
    const label nPull = 5000;
    b.s.vI = vector(deltaHalf/(nPull*dt), 0, 0);

    b.drive(dt, nPull);
    EXPECT_NEAR(-b.h.bondNormalForce/(0.5*sigmaC*A), 1, 1e-6);
    b.s.vI = Zero;
    b.s.wI = vector(0, 0, 10);
    b.s.wJ = vector(0, 0, -10);
    scalar Mmax = 0;
    const label broke = b.drive
    (
        dt, 10000000,
        [&](label, const contactForce&)
        {
            Mmax = max(Mmax, mag(b.h.bondBendingMoment));
        }
    );
    ASSERT_GT(broke, 0);
    EXPECT_NEAR(Mmax/(0.5*sigmaC*I/Rb), 1, 1e-3);
}


// A bonded pair under shear load turned rigidly by 90 degrees about e_z
// (both grains spin at w, i moving on the circle around j): the bond's
// force turns with the pair, its magnitude unchanged (objectivity of the
// incremental law: projection + spin of the stored force). Steps of
// w dt = 1e-6 rad (1.57e6 steps). The relative velocity of a step is
// the chord velocity, at phi/2 from the tangent at the new normal: a
// spurious normal increment r phi/2 per step, r (pi/2) phi/2 = 6e-10 m
// in all, kn A 6e-10 = 7e-5 N = 1.5e-3 of the shear force (a first-order
// error of the incremental scheme, vanishing with dt): tolerance 5e-3 of
// F_s on F_n; the magnitude of F_s is kept by the turning (1e-3), its
// direction turns with the pair (within 1e-2 rad).
TEST(parallelBond, rigidRotationLeavesTheBondUnloaded)
{
    const contactLaw law(makeDict(bondLaw()));
    pairState s;
    contactHistory h;
    cementPair(law, s, h);
    const scalar dt = 1e-8;
    // Shear preload along y: 1e-6 m in 1000 steps
    s.vI = vector(0, 1e-6/(1000*dt), 0);
    const scalar w = 100;
    law.visit
    (
        [&](const auto& kernel)
        {
            drive(kernel, law, s, h, dt, 1000, [](label, const contactForce&){});
            const scalar Fs0 = mag(h.bondShearForce);
            const scalar Fn0 = h.bondNormalForce;
            ASSERT_GT(Fs0, 0);
            // Rigid rotation about the centre of j: v_i = w e_z x x_i
            const label nRot = label(0.5*pi/(w*dt) + 0.5);
            for (label step = 0; step < nRot; ++step)
            {
                // Exact circular motion (midpoint velocity)
                const scalar phi = w*dt;
                const vector xOld(s.xI);
                s.xI = vector
                (
                    xOld.x()*std::cos(phi) - xOld.y()*std::sin(phi),
                    xOld.x()*std::sin(phi) + xOld.y()*std::cos(phi),
                    0
                );
                s.vI = (s.xI - xOld)/dt;
                s.wI = vector(0, 0, w);
                s.wJ = vector(0, 0, w);
                contactForce f;
                kernel.evaluate(law.pair(0, 0), s.geometry(), dt, h, f);
            }
            EXPECT_NEAR(mag(h.bondShearForce)/Fs0, 1, 1e-3);
            EXPECT_NEAR(h.bondNormalForce, Fn0, 5e-3*Fs0);
            // Initially along -y, now along +x (turned by 90 degrees)
            const vector e(h.bondShearForce/mag(h.bondShearForce));
            EXPECT_GT(e.x(), std::cos(1e-2));
        }
    );
}


// Broken is for ever: after a tensile failure the grains pushed back into
// contact feel Hertz only (no bond force), cement() refuses the pair, and
// a pair not touching at cementation never bonds.
TEST(parallelBond, breakageIsIrreversible)
{
    const contactLaw law(makeDict(bondLaw()));
    const auto& bond =
        dynamic_cast<const cohesionModels::parallelBond&>(law.cohesion());
    pairState s;
    contactHistory h;
    cementPair(law, s, h);
    EXPECT_FALSE(bond.cement(law.pair(0, 0), s.geometry(), 1, 2, h));

    law.visit
    (
        [&](const auto& kernel)
        {
            s.vI = vector(1e-3, 0, 0);
            const label broke = drive
            (
                kernel, law, s, h, 1e-8, 200000,
                [](label, const contactForce&){}
            );
            ASSERT_GT(broke, 0);
            EXPECT_TRUE(h.bond == contactHistory::bondState::broken);

            // Back into contact, overlap 1e-7 m, at rest
            s.xI = vector(2*R - 1e-7, 0, 0);
            s.vI = Zero;
            contactForce f;
            kernel.evaluate(law.pair(0, 0), s.geometry(), 1e-8, h, f);
            EXPECT_EQ(mag(f.bondForce), 0);
            EXPECT_GT(f.normalForce, 0);
            EXPECT_EQ(f.cohesionForce, 0);
            // The Hertz force only
            const scalar Es = law.pair(0, 0).effectiveYoungsModulus;
            const scalar FHertz =
                4.0/3.0*Es*std::sqrt(0.5*R)*std::pow(1e-7, 1.5);
            EXPECT_NEAR(f.force.x()/FHertz, 1, 1e-9);
            EXPECT_FALSE(bond.cement(law.pair(0, 0), s.geometry(), 1, 2, h));
            EXPECT_TRUE(h.bond == contactHistory::bondState::broken);

            // Apart: nothing, still broken
            s.xI = vector(2*R + 1e-7, 0, 0);
            kernel.evaluate(law.pair(0, 0), s.geometry(), 1e-8, h, f);
            EXPECT_EQ(mag(f.force), 0);
        }
    );

    contactHistory h2;
    pairState apart;
    apart.xI = vector(2*R + 1e-9, 0, 0);
    EXPECT_FALSE(bond.cement(law.pair(0, 0), apart.geometry(), 1, 2, h2));
    EXPECT_TRUE(h2.bond == contactHistory::bondState::none);
}


// Bad input: both radius entries, or neither, is an error naming them.
TEST(parallelBond, radiusEntriesExclusive)
{
    EXPECT_THROW
    (
        contactLaw
        (
            makeDict
            (
                lawText
                (
                    "contactModel hertzMindlin; cohesionModel parallelBond;"
                    " parallelBondCoeffs { radiusMultiplier 0.5;"
                    " bondRadius 1e-4; tensileStrength 1e6; }"
                )
            )
        ),
        Foam::error
    );
    EXPECT_THROW
    (
        contactLaw
        (
            makeDict
            (
                lawText
                (
                    "contactModel hertzMindlin; cohesionModel parallelBond;"
                    " parallelBondCoeffs { tensileStrength 1e6; }"
                )
            )
        ),
        Foam::error
    );
}


// ************************************************************************* //
