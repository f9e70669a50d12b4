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
    hertzMindlin against Johnson's closed form of the elastic Hertz impact
    (Johnson 1985, Contact Mechanics, Sec. 11.4):
        d_max = [15 m* v0^2/(16 E* sqrt(R*))]^(2/5),
        t_c   = 2.9432 d_max/v0,
    for two unequal spheres and a sphere on a wall, and the restitution
    coefficient recovered from impacts at several speeds.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"
#include "twoParticleContact.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Johnson's closed form; Estar, Rstar, mstar by hand from the inputs
void checkJohnson
(
    const twoParticleContact& pair,
    const scalar Estar,
    const scalar Rstar,
    const scalar mstar,
    const scalar v0
)
{
    const scalar dMax =
        std::pow(15*mstar*v0*v0/(16*Estar*std::sqrt(Rstar)), 0.4);
    // 2.9432 = 2 (5 sqrt(pi)/4) Gamma(2/5)/Gamma(9/10) / (5/4)^... the
    // integral of Johnson Eq. 11.24: t_c = 2.94 d_max/v0 (4 digits)
    const scalar tContact = 2.9432*dMax/v0;

    // Time step: t_c/20000. Velocity Verlet errors are O(dt^2) ~ 1e-8
    // and the separation instant is interpolated within a step (< 5e-5
    // of t_c), so 1 % (the requirement) has a margin of 100;
    // the 4-digit constant limits the duration check to ~1e-4.
    const twoParticleContact::impactResult res =
        pair.impact(v0, tContact/20000);

    EXPECT_NEAR(res.maxOverlap, dMax, 0.01*dMax);
    EXPECT_NEAR(res.contactDuration, tContact, 0.01*tContact);
    // Tighter, as evidence of exactness: 0.05 %
    EXPECT_NEAR(res.maxOverlap, dMax, 5e-4*dMax);
    EXPECT_NEAR(res.contactDuration, tContact, 5e-4*tContact);
    // Elastic: the rebound speed is the impact speed
    EXPECT_NEAR(res.restitution, 1, 1e-3);
    // F_max = (4/3) E* sqrt(R*) d_max^(3/2) (Johnson Eq. 11.22)
    const scalar FMax = (4.0/3.0)*Estar*std::sqrt(Rstar)*std::pow(dMax, 1.5);
    EXPECT_NEAR(res.maxNormalForce, FMax, 1e-3*FMax);
}

} // End anonymous namespace


TEST(hertzMindlin, elasticImpactOfUnequalSpheres)
{
    const contactLaw law
    (
        makeDict(lawText("contactModel hertzMindlin;", 1.0))
    );

    const scalar RI = 0.5e-3;
    const scalar RJ = 0.3e-3;
    const scalar mI = sphereMass(RI);
    const scalar mJ = sphereMass(RJ);
    const label sand = law.materials().index("sand");

    const twoParticleContact pair(law, sand, sand, RI, RJ, mI, mJ);

    // By hand: E* = 1/(2 (1 - 0.25^2)/5e7) = 2.6666667e7 Pa,
    // R* = 0.5*0.3/0.8 mm = 0.1875 mm, m* = mI mJ/(mI + mJ)
    for (const scalar v0 : {0.1, 1.0})
    {
        checkJohnson(pair, 5e7/(2*0.9375), 0.1875e-3, mI*mJ/(mI + mJ), v0);
    }
}


TEST(hertzMindlin, elasticImpactOnWall)
{
    const contactLaw law
    (
        makeDict(lawText("contactModel hertzMindlin;", 1.0))
    );

    const scalar RI = 0.385e-3;
    const scalar mI = sphereMass(RI);
    const label sand = law.materials().index("sand");
    const label wall = law.materials().index("wall");

    const twoParticleContact pair(law, sand, wall, RI, -1, mI, 0);

    // By hand: 1/E* = 0.9375/5e7 + 0.91/2e8 = 2.33e-8; R* = R, m* = m
    for (const scalar v0 : {0.1, 1.0})
    {
        checkJohnson(pair, 1/2.33e-8, RI, mI, v0);
    }
}


TEST(hertzMindlin, restitutionRecovered)
{
    const scalar RI = 0.5e-3;
    const scalar RJ = 0.3e-3;

    for (const scalar e : {0.3, 0.5, 0.9})
    {
        const contactLaw law
        (
            makeDict(lawText("contactModel hertzMindlin;", e))
        );
        const label sand = law.materials().index("sand");
        const twoParticleContact pair
        (
            law, sand, sand, RI, RJ, sphereMass(RI), sphereMass(RJ)
        );
        const twoParticleContact onWall
        (
            law, sand, law.materials().index("wall"), RI, -1,
            sphereMass(RI), 0
        );

        for (const scalar v0 : {0.01, 0.1, 1.0, 5.0})
        {
            // dt: 1/20000 of the elastic contact time (as above): the
            // integration error is far below the 1 % asked for
            const scalar mstar =
                sphereMass(RI)*sphereMass(RJ)/(sphereMass(RI) + sphereMass(RJ));
            const scalar Rstar = RI*RJ/(RI + RJ);
            const scalar Estar = 5e7/(2*0.9375);
            const scalar tc =
                2.9432*std::pow(15*mstar*v0*v0/(16*Estar*std::sqrt(Rstar)), 0.4)
               /v0;

            EXPECT_NEAR(pair.impact(v0, tc/20000).restitution, e, 0.01*e)
                << "e = " << e << ", v0 = " << v0;
            EXPECT_NEAR(onWall.impact(v0, tc/20000).restitution, e, 0.01*e)
                << "wall, e = " << e << ", v0 = " << v0;
        }
    }
}


// ************************************************************************* //
