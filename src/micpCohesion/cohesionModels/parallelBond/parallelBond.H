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
    Foam::cohesionModels::parallelBond

Group
    grpMicpCohesion

Description
    Parallel-bond cementation (Potyondy & Cundall 2004, Int. J. Rock Mech.
    Min. Sci. 41:1329-1364, Sec. 2.2, Eqs. 10-15): the calcite bridge of a
    cemented contact is an elastic disc of radius Rb on the contact plane,
    acting in parallel with the Hertz-Mindlin contact, that carries a
    normal force, a shear force, a twisting and a bending moment, and
    breaks for ever when the stress at its rim exceeds its strength.

    Geometry (R_i, R_j the grain radii):
    \f[
        R_b = \lambda \min(R_i, R_j)\ \mathrm{or\ given}, \quad
        A = \pi R_b^2, \quad I = \frac{\pi R_b^4}{4}, \quad
        J = \frac{\pi R_b^4}{2}
    \f]
    Stiffness per unit area [Pa/m]: kn, ks given, or from the bond
    modulus E_b (P&C 2004 Eq. 23: kn = E_b/(R_i + R_j)) and the ratio
    kn/ks (P&C 2004, Lac du Bonnet granite: 2.5).

    Incremental force-displacement law (P&C 2004 Eq. 11), on grain i,
    e_n from j to i, contact point at c_i = R_i - d_n/2 from i (as
    tangentialHistory), v_r = v_i - v_j, omega_r = omega_i - omega_j:
    \f[
        \Delta F_n = -k_n A\, (v_r\cdot e_n) \Delta t, \quad
        \Delta F_s = -k_s A\, v_t \Delta t
    \f]
    \f[
        \Delta M_t = -k_s J\, (\omega_r\cdot e_n) \Delta t, \quad
        \Delta M_b = -k_n I\, \omega_{r,t} \Delta t
    \f]
    with v_t the tangential velocity at the contact point (tangentialHistory)
    and omega_r,t the part of omega_r in the contact plane. F_n > 0 is
    compressive (as f.normalForce). Before the increment, the stored shear
    force and bending moment are turned with the contact plane: projected
    onto the new plane at constant magnitude, then rotated about e_n by
    the mean spin of the two grains, (omega_i + omega_j)/2 . e_n dt (so a
    rigid rotation of the pair leaves the bond unloaded).

    Forces and torques: F_i = F_n e_n + F_s, F_j = -F_i,
    T_i = -c_i e_n x F_s + M_t e_n + M_b, T_j = -c_j e_n x F_s - M_t e_n
    - M_b.

    Failure (P&C 2004 Eq. 12): the bond breaks, at the step where
    \f[
        \sigma_{max} = -\frac{F_n}{A} + \frac{|M_b| R_b}{I} \ge s\,\sigma_c
        \quad \mathrm{or} \quad
        \tau_{max} = \frac{|F_s|}{A} + \frac{|M_t| R_b}{J} \ge s\,\tau_c
    \f]
    (s the relative strength of the bond, mean 1, from
    bondStrengthDistribution, reproducible per id pair); its forces are
    then dropped, and it never re-forms. A broken or never bonded contact
    is plain Hertz-Mindlin with friction (no cohesion).

    Strengths: sigma_c the tensile strength of the MICP cement (paper
    Sec. 4.1 after Ham et al. 2022: 35 kPa for CC < 17 %, micpCalibrate);
    tau_c the shear strength, by default equal to sigma_c (P&C 2004 set
    equal mean normal and shear bond strengths for their granite).

    While intact the bond holds across a gap (d_n <= 0): the contact
    kernel then evaluates the bond only (no Hertz, no friction), and the
    cloud keeps an intact bonded pair in its neighbour list whatever the
    skin. Bonds are formed by cement() between grains touching (d_n > 0)
    at cementation (demCloud::cement, efaPrepareSpecimen), with zero bond
    force (the stress-free reference state); never with walls.

    The time-step check of demCloud::cement() includes the bond
    frequencies (see demCloud).

Usage
    \verbatim
    cohesionModel   parallelBond;
    parallelBondCoeffs
    {
        radiusMultiplier        0.19;   // lambda (or bondRadius [m])
        bondYoungsModulus       5e7;    // E_b [Pa] (or normalStiffness)
        stiffnessRatio          2.5;    // kn/ks
        tensileStrength         35e3;   // sigma_c [Pa]
        shearStrength           35e3;   // tau_c [Pa]
        distribution            lognormal;
        coefficientOfVariation  0.5;
        seed                    1;
    }
    \endverbatim

    \table
        Property          | Description                       | Required | Default
        radiusMultiplier  | lambda: Rb = lambda min(R_i, R_j) | one of the two |
        bondRadius        | Rb [m], the same for every bond   | one of the two |
        normalStiffness   | kn [Pa/m]                         | no | E_b/(R_i + R_j)
        shearStiffness    | ks [Pa/m]                         | no | kn/stiffnessRatio
        bondYoungsModulus | E_b [Pa] (if no normalStiffness)  | no | 2 Y* of the pair
        stiffnessRatio    | kn/ks                             | no | 2.5
        tensileStrength   | sigma_c [Pa]                      | yes |
        shearStrength     | tau_c [Pa]                        | no | tensileStrength
        (distribution entries) | see bondStrengthDistribution | no | uniform, CoV 0
    \endtable

SourceFiles
    parallelBond.C

\*---------------------------------------------------------------------------*/

#ifndef cohesionModels_parallelBond_H
#define cohesionModels_parallelBond_H

#include "bondingCohesionModel.H"
#include "noCohesion.H"
#include "bondStrengthDistribution.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactForce.H"
#include "contactPairCoefficients.H"
#include "mathematicalConstants.H"

registerContactLawModel(cohesion, parallelBond)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*\
                        Class parallelBond Declaration
\*---------------------------------------------------------------------------*/

class parallelBond
:
    public bondingCohesionModel
{
public:

    //- The section of one bond
    struct section
    {
        //- Bond radius Rb [m]
        scalar radius;

        //- Area A [m^2]
        scalar area;

        //- Second moment of area I [m^4]
        scalar I;

        //- Polar second moment J [m^4]
        scalar J;

        //- Normal and shear stiffness per unit area [Pa/m]
        scalar kn;
        scalar ks;
    };


    //- The inline kernel: no cohesion in the normal force (noCohesion's),
    //  the bond in parallel with the contact (bonded, bondForce)
    struct kernel
    :
        public noCohesion::kernel
    {
        //- Radius multiplier lambda (used if bondRadius <= 0)
        scalar radiusMultiplier;

        //- Fixed bond radius [m] (<= 0: from lambda)
        scalar bondRadius;

        //- kn [Pa/m] (<= 0: from the bond modulus)
        scalar normalStiffness;

        //- ks [Pa/m] (<= 0: kn/stiffnessRatio)
        scalar shearStiffness;

        //- Bond modulus E_b [Pa] (<= 0: 2 Y* of the pair)
        scalar bondYoungsModulus;

        //- kn/ks
        scalar stiffnessRatio;

        //- Mean tensile and shear strengths [Pa]
        scalar tensileStrength;
        scalar shearStrength;


        //- The section of the bond of the contact g
        inline section bondSection
        (
            const contactPairCoefficients& c,
            const contactGeometry& g
        ) const
        {
            section s;
            s.radius =
                bondRadius > 0
              ? bondRadius
              : radiusMultiplier*min(g.radiusI, g.radiusJ);
            const scalar R2 = s.radius*s.radius;
            s.area = constant::mathematical::pi*R2;
            s.I = 0.25*s.area*R2;
            s.J = 0.5*s.area*R2;
            const scalar Eb =
                bondYoungsModulus > 0
              ? bondYoungsModulus
              : 2*c.effectiveYoungsModulus;
            s.kn =
                normalStiffness > 0
              ? normalStiffness
              : Eb/(g.radiusI + g.radiusJ);
            s.ks = shearStiffness > 0 ? shearStiffness : s.kn/stiffnessRatio;
            return s;
        }

        //- Is the bond of h intact?
        inline bool bonded(const contactHistory& h) const
        {
            return h.bond == contactHistory::bondState::intact;
        }

        //- Update the bond of h and add its force and torques to f; the
        //  bond breaks (for ever) when its rim stress exceeds its strength
        inline void bondForce
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const scalar deltaT,
            contactHistory& h,
            contactForce& f
        ) const
        {
            if (h.bond != contactHistory::bondState::intact)
            {
                return;
            }

            const section s(bondSection(c, g));
            const vector& en = g.normal;
            const scalar cI = g.radiusI - 0.5*g.overlap;
            const scalar cJ = g.radiusJ - 0.5*g.overlap;

            // Turn the stored shear force and bending moment with the
            // contact plane: projection at constant magnitude, then the
            // mean spin about e_n
            const scalar spin =
                0.5*((g.omegaI + g.omegaJ) & en)*deltaT;
            turn(en, spin, h.bondShearForce);
            turn(en, spin, h.bondBendingMoment);

            // Increments (P&C 2004 Eq. 11)
            const vector& vr = g.relativeVelocity;
            const scalar vn = vr & en;
            const vector vt =
                vr - vn*en - ((cI*g.omegaI + cJ*g.omegaJ) ^ en);
            const vector wr(g.omegaI - g.omegaJ);
            const scalar wn = wr & en;

            h.bondNormalForce -= s.kn*s.area*vn*deltaT;
            h.bondShearForce -= (s.ks*s.area*deltaT)*vt;
            h.bondTwistingMoment -= s.ks*s.J*wn*deltaT;
            h.bondBendingMoment -= (s.kn*s.I*deltaT)*(wr - wn*en);

            // Rim stresses (P&C 2004 Eq. 12); strength factor in
            // bondCohesionEnergyDensity (see contactHistory)
            const scalar sigma =
                -h.bondNormalForce/s.area
              + mag(h.bondBendingMoment)*s.radius/s.I;
            const scalar tau =
                mag(h.bondShearForce)/s.area
              + mag(h.bondTwistingMoment)*s.radius/s.J;
            const scalar strength = h.bondCohesionEnergyDensity;

            if
            (
                sigma >= strength*tensileStrength
             || tau >= strength*shearStrength
            )
            {
                h.breakBond();
                return;
            }

            const vector enXFs(en ^ h.bondShearForce);
            const vector M(h.bondTwistingMoment*en + h.bondBendingMoment);

            f.bondForce = h.bondNormalForce*en + h.bondShearForce;
            f.force += f.bondForce;
            f.torqueI += M - cI*enXFs;
            f.torqueJ -= M + cJ*enXFs;
        }

        //- Turn a vector of the old contact plane into the plane normal to
        //  en (constant magnitude), then by the angle phi about en
        inline static void turn(const vector& en, const scalar phi, vector& a)
        {
            const scalar a2 = magSqr(a);
            if (a2 <= 0)
            {
                return;
            }
            a -= (a & en)*en;
            const scalar p2 = magSqr(a);
            if (p2 > 0)
            {
                a *= sqrt(a2/p2);
            }
            a += phi*(en ^ a);
        }
    };


private:

    // Private Data

        //- The kernel coefficients
        kernel coeffs_;

        //- Relative strength distribution
        autoPtr<bondStrengthDistribution> distribution_;


public:

    //- Runtime type information
    TypeName("parallelBond");


    // Constructors

        //- Construct from the contact law dictionary
        explicit parallelBond(const dictionary& dict);



    // Member Functions

        //- The inline kernel
        kernel makeKernel() const
        {
            return coeffs_;
        }

        //- The relative strength s of the bond between idI and idJ
        scalar strengthFactor(const label idI, const label idJ) const;

        //- Never a wall contact
        virtual bool bondsTo(const contactGeometry& g) const
        {
            return !g.wall;
        }

        //- Bond the touching, never bonded contact of particles idI and
        //  idJ, stress-free
        virtual void makeBond
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const label idI,
            const label idJ,
            contactHistory& h
        ) const;

        //- Square of the highest angular frequency [1/s^2] of the bond of
        //  the contact g between grains of masses mI, mJ and moments of
        //  inertia JI, JJ (each mode alone, the other grain fixed if its
        //  mass is infinite: pass 0 for 1/m)
        virtual scalar bondFrequencySqr
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const scalar invMassI,
            const scalar invMassJ,
            const scalar invInertiaI,
            const scalar invInertiaJ
        ) const;


    // Per-contact state: the forces and moments of the intact bonds

        //- The restart file: parallelBondState
        virtual word contactStateName() const
        {
            return "parallelBondState";
        }

        //- Is the bond of h intact?
        virtual bool hasContactState(const contactHistory& h) const
        {
            return h.bond == contactHistory::bondState::intact;
        }

        //- Write normalForce, shearForce, twistingMoment, bendingMoment
        virtual void writeContactState
        (
            const UList<const contactHistory*>& h,
            Ostream& os
        ) const;

        //- Read them back (sizes checked against h)
        virtual label readContactState
        (
            const dictionary& dict,
            const UList<contactHistory*>& h
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
