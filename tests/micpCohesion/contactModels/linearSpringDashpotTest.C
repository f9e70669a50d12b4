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
    linearSpringDashpot against the damped linear oscillator (exact):
    restitution e and contact time pi/sqrt(k/m* (1 - beta^2)) for any
    impact speed.

\*---------------------------------------------------------------------------*/

#include "testContactLaws.H"
#include "twoParticleContact.H"

#undef Log
#include <gtest/gtest.h>

#include <cmath>

using namespace Foam;
using namespace Foam::testContactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(linearSpringDashpot, dampedOscillator)
{
    const scalar kn = 1e4;
    const scalar RI = 0.5e-3;
    const scalar RJ = 0.3e-3;
    const scalar mI = sphereMass(RI);
    const scalar mJ = sphereMass(RJ);
    const scalar mstar = mI*mJ/(mI + mJ);

    for (const scalar e : {0.3, 0.5, 0.9})
    {
        const contactLaw law
        (
            makeDict
            (
                lawText
                (
                    "contactModel linearSpringDashpot;"
                    " linearSpringDashpotCoeffs { normalStiffness 1e4; }", e
                )
            )
        );
        const twoParticleContact pair(law, 0, 0, RI, RJ, mI, mJ);

        // Damped oscillator m x'' + g x' + k x = 0, zeta = -beta:
        // half period pi/(omega0 sqrt(1 - zeta^2)), e = exp(-pi zeta/...)
        const scalar lnE = std::log(e);
        const scalar zeta2 = lnE*lnE/(lnE*lnE + M_PI*M_PI);
        const scalar tc = M_PI/std::sqrt(kn/mstar*(1 - zeta2));

        for (const scalar v0 : {0.01, 1.0})
        {
            // dt = tc/20000: Verlet errors O(1e-8); 1e-3 margin
            const twoParticleContact::impactResult res =
                pair.impact(v0, tc/20000);
            EXPECT_NEAR(res.restitution, e, 1e-3*e);
            EXPECT_NEAR(res.contactDuration, tc, 1e-3*tc);
        }
    }
}


// ************************************************************************* //
