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
    Foam::wallLaw

Group
    grpErosionFunctionObjects

Description
    Friction velocity u_tau from the velocity U_p tangential to a wall at the
    distance y from it (the centre of the wall-adjacent cell), by the law of
    the wall.

    Smooth wall: the log law in OpenFOAM's form (as its wall functions,
    nutkWallFunction, nutUWallFunction),
    \f[
        \frac{U_p}{u_\tau} = \frac{1}{\kappa} \ln\left(E \frac{y u_\tau}{\nu}\right)
    \f]
    solved for u_tau by Newton's method, spliced with the viscous sublayer
    U_p/u_tau = y u_tau/nu below y+ = yPlusLam, the y+ at which the two laws
    cross (11.53 for kappa = 0.41, E = 9.8), as OpenFOAM's
    nutWallFunction::yPlusLam does.

    Rough wall (equivalent sand roughness k_s > 0), the fully rough log law
    (Nikuradse 1933; Schlichting and Gersten, Boundary-Layer Theory, 8th ed.,
    Eq. 17.36 with B_r = 8.5):
    \f[
        \frac{U_p}{u_\tau} = \frac{1}{\kappa} \ln\left(\frac{y}{k_s}\right) + 8.5
    \f]
    The two log laws give the same u_tau at k_s^+ = k_s u_tau/nu =
    exp(kappa 8.5 - ln E) = 3.33; frictionVelocity() takes the wall as
    hydraulically smooth below that k_s^+ (computed with the rough u_tau)
    and fully rough above. (Between k_s^+ = 3.3 and 70 the real wall is
    transitional; both laws are within their accuracy there.)

    \vartable
        U_p     | velocity tangential to the wall at the cell centre [m/s]
        y       | distance of the cell centre from the wall [m]
        \kappa  | von Karman constant, 0.41 [-]
        E       | log-law constant, 9.8 [-] (B = ln(E)/kappa = 5.57)
        k_s     | equivalent sand roughness [m]
    \endvartable

    Constants: kappa = 0.41 and E = 9.8 are OpenFOAM's wall-function
    defaults (Launder and Spalding 1974, Comput. Methods Appl. Mech. Eng.
    3:269); 8.5 is Nikuradse's fully rough constant.

SourceFiles
    wallLaw.C

\*---------------------------------------------------------------------------*/

#ifndef wallLaw_H
#define wallLaw_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class wallLaw Declaration
\*---------------------------------------------------------------------------*/

class wallLaw
{
public:

    // Static Data

        //- Von Karman constant (OpenFOAM's wall-function default)
        static constexpr scalar kappaDefault = 0.41;

        //- Log-law constant E (OpenFOAM's wall-function default)
        static constexpr scalar EDefault = 9.8;

        //- Additive constant of the fully rough log law (Nikuradse)
        static constexpr scalar roughConstant = 8.5;


    // Static Member Functions

        //- The y+ at which the viscous sublayer u+ = y+ and the log law
        //  u+ = ln(E y+)/kappa cross (as nutWallFunction::yPlusLam)
        static scalar yPlusLam(const scalar kappa, const scalar E);

        //- Friction velocity [m/s] of a smooth wall: log law spliced with
        //  the viscous sublayer at yPlusLam
        static scalar smoothFrictionVelocity
        (
            const scalar Up,
            const scalar y,
            const scalar nu,
            const scalar kappa = kappaDefault,
            const scalar E = EDefault
        );

        //- Friction velocity [m/s] from the fully rough log law; fails if
        //  y is so small against k_s that the law gives U_p/u_tau <= 0
        static scalar roughFrictionVelocity
        (
            const scalar Up,
            const scalar y,
            const scalar roughness,
            const scalar kappa = kappaDefault
        );

        //- Friction velocity [m/s]: smooth law if roughness = 0 or
        //  k_s+ < 3.33, else the fully rough law
        static scalar frictionVelocity
        (
            const scalar Up,
            const scalar y,
            const scalar nu,
            const scalar roughness,
            const scalar kappa = kappaDefault,
            const scalar E = EDefault
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
