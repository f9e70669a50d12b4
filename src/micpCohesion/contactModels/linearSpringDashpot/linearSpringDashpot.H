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
    Foam::contactModels::linearSpringDashpot

Group
    grpMicpCohesion

Description
    Linear spring-dashpot normal contact (Cundall & Strack 1979) with the
    history tangential spring (tangentialHistory.H):
    \f[
        F_n = k_n d_n - \gamma_n v_n, \quad
        \gamma_n = -2\beta\sqrt{m^* k_n}, \quad
        \gamma_t = -2\beta\sqrt{m^* k_t}
    \f]
    With this damping the normal motion is a damped linear oscillator
    with damping ratio -beta, whose restitution is exactly e (e =
    exp(-pi zeta/sqrt(1-zeta^2)), e.g. Schaefer, Dippel & Wolf 1996) and
    whose contact time is pi/sqrt(k_n/m^* (1 - beta^2)), independent of
    the impact speed. k_t = tangentialStiffnessRatio k_n (2/7 keeps the
    normal and tangential periods equal for solid spheres, Schaefer et
    al. 1996).

    Beyond OpenFOAM's PairSpringSliderDashpot (b = 1): damping from the
    restitution coefficient per material pair, a tangential spring kept at
    the Coulomb limit while sliding.

Usage
    \verbatim
    contactModel    linearSpringDashpot;
    linearSpringDashpotCoeffs
    {
        normalStiffness          1e4;    // k_n [N/m]
        tangentialStiffnessRatio 0.2857; // k_t/k_n [-]
    }
    \endverbatim

    \table
        Property                 | Description          | Required | Default
        normalStiffness          | k_n > 0 [N/m]        | yes |
        tangentialStiffnessRatio | k_t/k_n > 0          | no  | 2/7
    \endtable

SourceFiles
    linearSpringDashpot.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_linearSpringDashpot_H
#define contactModels_linearSpringDashpot_H

#include "contactModel.H"
#include "contactGeometry.H"
#include "contactStiffness.H"

registerContactLawModel(contact, linearSpringDashpot)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

/*---------------------------------------------------------------------------*                     Class linearSpringDashpot Declaration
\*---------------------------------------------------------------------------*/

class linearSpringDashpot
:
    public contactModel
{
    // Private Data

        //- Normal stiffness k_n [N/m]
        const scalar normalStiffness_;

        //- k_t/k_n
        const scalar tangentialStiffnessRatio_;


public:

    //- The inline contact kernel
    struct kernel
    {
        //- Stiffness and damping of one contact
        inline void stiffness
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            contactStiffness& k
        ) const
        {
            k.kn = c.normalStiffness;
            k.kt = c.tangentialStiffness;
            k.gamman = -2*c.beta*std::sqrt(g.effectiveMass*k.kn);
            k.gammat = -2*c.beta*std::sqrt(g.effectiveMass*k.kt);
        }
    };


    //- Runtime type information
    TypeName("linearSpringDashpot");


    // Constructors

        //- Construct from the contact law dictionary
        explicit linearSpringDashpot(const dictionary& dict);


    // Member Functions

        //- Set k_n, k_t of every pair
        virtual void setCoefficients(contactPairCoefficients& c) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
