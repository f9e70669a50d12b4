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
    Foam::micpCementation

Group
    grpMicpCohesion

Description
    Calibration of the SJKR cohesion of MICP-cemented sand from the
    calcite content CC = m_calcite/m_sand (paper Sec. 4.1, after Ham et
    al. 2022): precipitation pattern, bond radius and area, tensile
    strength, maximum tensile force of a contact, and the cohesion energy
    density chi.

    Cement volume per grain volume (mass ratio over the density ratio):
    \f[ v = CC\, G_s/G_c \f]

    Precipitation pattern (paper Sec. 4.1: grain coating for CC < 15 %,
    meniscus filling for 15-25 %, flat torus above 20 %). The overlap
    20-25 % is resolved in favour of the flat torus: with 'auto',
    grainCoating for CC < 0.15, meniscusFilling for 0.15 <= CC < 0.20,
    flatTorus for CC >= 0.20. Geometries:
    - grainCoating: a uniform shell of thickness t on each grain,
      \f$ (1 + t/R)^3 = 1 + v \f$; two coated grains with cores touching
      bond over the intersection circle of spheres of radii R_i + t_i and
      R_j + t_j at distance R_i + R_j; for equal grains
      \f$ a^2 = (R+t)^2 - R^2 = 2Rt + t^2 \f$.
    - meniscusFilling: all cement at the n contacts of a grain (contact
      cement, Dvorkin, Nur & Yin 1994, Mech. Mater. 18:351, scheme 1;
      Mavko et al., The Rock Physics Handbook, 'cemented sand model'):
      \f$ a/R = 2\,[v/(3n)]^{1/4} \f$, the small-bond limit of the ring
      below.
    - flatTorus: the cement ring fills the gap between the two spheres
      out to radius a, with a flat (cylindrical) outer face; per contact
      it holds 2 v (4/3 pi R^3)/n, and its exact volume
      \f$ V(a) = 4\pi[R a^2/2 - (R^3 - (R^2-a^2)^{3/2})/3] \f$
      is solved for a by bisection.
    For unequal grains the last two use R = 2R*. Bond area A = pi a^2.

    Tensile strength (paper Sec. 4.1, Ham et al. 2022): 35 kPa for
    CC < 17 %, 8 kPa above; maximum tensile force F = sigma_t A.

    Cohesion energy density chi: the SJKR force at the equilibrium state
    of the contact equals F. Equilibrium model: two grains at rest, the
    Hertz repulsion balancing the SJKR attraction plus an optional
    compressive load P (damping and tangential forces vanish at rest):
    \f[
        \frac{4}{3} Y^* \sqrt{R^*} d_n^{3/2} = F + P, \quad
        \chi = F / A_{SJKR}(d_n)
    \f]
    (the lens area of sjkr.H at that overlap). chi then depends on the
    stiffness: the paper's 9500 J/m^3 cannot be reproduced without its
    Young's modulus (not given in the paper); micpCalibrate prints both.

Usage
    \verbatim
    calciteContent                 0.0457;  // CC, mass fraction
    grainDiameter                  0.77e-3; // D50 [m]
    \endverbatim

    \table
        Property               | Description                | Required | Default
        calciteContent         | CC = m_calcite/m_sand, [0,1] | yes |
        grainDiameter          | grain (D50) diameter [m]   | yes |
        partnerGrainDiameter   | diameter of the other grain [m] | no | grainDiameter
        sandSpecificGravity    | G_s (quartz)               | no  | 2.65
        calciteSpecificGravity | G_c (calcite)              | no  | 2.71
        precipitationPattern   | auto, grainCoating, meniscusFilling, flatTorus | no | auto
        coordinationNumber     | contacts per grain n (Dvorkin and Nur 1996: 9) | no | 9
        tensileStrengthBelowTransition | sigma_t for CC < transition [Pa] | no | 35e3
        tensileStrengthAboveTransition | sigma_t for CC >= transition [Pa] | no | 8e3
        tensileStrengthTransition | CC of the switch        | no  | 0.17
    \endtable

SourceFiles
    micpCementation.C

\*---------------------------------------------------------------------------*/

#ifndef micpCementation_H
#define micpCementation_H

#include "dictionary.H"
#include "MinMax.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                       Class micpCementation Declaration
\*---------------------------------------------------------------------------*/

class micpCementation
{
public:

    // Public Data Types

        //- Calcite precipitation patterns
        enum class precipitationPattern
        {
            automatic,
            grainCoating,
            meniscusFilling,
            flatTorus
        };

        //- Their names ('auto' for automatic)
        static const Enum<precipitationPattern> precipitationPatternNames;


private:

    // Private Data

        //- Calcite content CC (mass fraction)
        scalar calciteContent_;

        //- Grain radii [m]
        scalar radiusI_;
        scalar radiusJ_;

        //- Specific gravities
        scalar sandSpecificGravity_;
        scalar calciteSpecificGravity_;

        //- Pattern used (never automatic)
        precipitationPattern pattern_;

        //- Coordination number
        scalar coordinationNumber_;

        //- Tensile strength law
        scalar tensileStrengthBelow_;
        scalar tensileStrengthAbove_;
        scalar tensileStrengthTransition_;

        //- Results
        scalar coatingThickness_;
        scalar bondRadius_;


    // Private Member Functions

        //- Compute the bond geometry
        void calculate();


public:

    // Constructors

        //- Construct from dictionary
        explicit micpCementation(const dictionary& dict);


    // Static Member Functions

        //- The pattern of the paper's CC ranges (see Description)
        static precipitationPattern patternOf(const scalar calciteContent);

        //- Elastic overlap of a Hertz contact carrying the force F [N]
        static scalar hertzOverlap
        (
            const scalar force,
            const scalar effectiveYoungsModulus,
            const scalar effectiveRadius
        );

        //- chi whose SJKR force at the equilibrium of a resting contact
        //  (Hertz = SJKR + load) equals force; RJ <= 0 for a wall
        static scalar selfConsistentCohesionEnergyDensity
        (
            const scalar force,
            const scalar effectiveYoungsModulus,
            const scalar RI,
            const scalar RJ,
            const scalar load = 0
        );

        //- The SJKR area at overlap d_n; RJ <= 0 for a wall
        static scalar sjkrArea
        (
            const scalar RI,
            const scalar RJ,
            const scalar overlap
        );


    // Member Functions

        //- Calcite content
        scalar calciteContent() const
        {
            return calciteContent_;
        }

        //- Cement volume per grain volume v = CC G_s/G_c
        scalar cementVolumeRatio() const;

        //- Pattern used
        precipitationPattern pattern() const
        {
            return pattern_;
        }

        //- Coating thickness t of grain i (0 unless grainCoating) [m]
        scalar coatingThickness() const
        {
            return coatingThickness_;
        }

        //- Bond contact radius a [m]
        scalar bondRadius() const
        {
            return bondRadius_;
        }

        //- Bond area pi a^2 [m^2]
        scalar bondArea() const;

        //- Tensile strength of the cement [Pa]
        scalar tensileStrength() const;

        //- Maximum tensile force of a contact sigma_t A [N]
        scalar maxTensileForce() const;

        //- Effective radius of the grain pair [m]
        scalar effectiveRadius() const
        {
            return radiusI_*radiusJ_/(radiusI_ + radiusJ_);
        }

        //- Grain radii [m]
        scalar radiusI() const
        {
            return radiusI_;
        }

        scalar radiusJ() const
        {
            return radiusJ_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
