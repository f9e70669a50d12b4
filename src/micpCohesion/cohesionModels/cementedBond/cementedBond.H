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
    Foam::cohesionModels::cementedBond

Group
    grpMicpCohesion

Description
    Heterogeneous, non-healing MICP cementation (beyond the paper, which
    explains its overestimated erosion rates by its uniform bonds, Sec. 5):

    - cement() is called once, when cementation is applied, for every
      pair of grains then touching (d_n > 0): the bond gets a tensile
      strength F_b = meanTensileForce s, s drawn from a
      bondStrengthDistribution (reproducible per particle-id pair), and
      the cohesion energy density chi_b whose SJKR force at the resting
      equilibrium equals F_b (micpCementation::
      selfConsistentCohesionEnergyDensity with the pair's Y*).
    - While intact the bond pulls with the SJKR law -chi_b A (sjkr.H).
    - Break criterion (normal separation): the bond breaks at the first
      evaluation with d_n <= 0, i.e. when the grains separate. Under the
      SJKR + Hertz law this is a force criterion too: the largest net
      pull a bonded contact resists is (4/27) F_b (the maximum of
      chi_b A - F_Hertz, at d_n = (4/9) d_eq, small-overlap areas), and a
      larger pull separates the grains.
    - A broken bond never re-forms, and pairs that were not touching at
      cementation never bond: these contacts are plain frictional
      (healedCohesion none), or optionally SJKR/SJKR2 with the pair's
      cohesionEnergyDensity (healedCohesion sjkr, sjkr2).

    Plain LIGGGHTS SJKR stays available as cohesionModel sjkr.

Usage
    \verbatim
    cohesionModel   cementedBond;
    cementedBondCoeffs
    {
        meanTensileForce        4.8e-4;     // [N], micpCalibrate
        distribution            lognormal;  // uniform | lognormal | table
        coefficientOfVariation  0.5;
        seed                    1;
        healedCohesion          none;       // none | sjkr | sjkr2
    }
    \endverbatim

    \table
        Property         | Description                         | Required | Default
        meanTensileForce | mean bond strength F_b >= 0 [N]     | yes |
        healedCohesion   | cohesion of unbonded contacts       | no  | none
        (distribution entries) | see bondStrengthDistribution  | yes |
    \endtable

SourceFiles
    cementedBond.C

\*---------------------------------------------------------------------------*/

#ifndef cohesionModels_cementedBond_H
#define cohesionModels_cementedBond_H

#include "bondingCohesionModel.H"
#include "sjkr.H"
#include "sjkr2.H"
#include "bondStrengthDistribution.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactPairCoefficients.H"

registerContactLawModel(cohesion, cementedBond)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*                        Class cementedBond Declaration
\*---------------------------------------------------------------------------*/

class cementedBond
:
    public bondingCohesionModel
{
public:

    // Public Data Types

        //- Cohesion of contacts without an intact bond
        enum class healedCohesionType
        {
            none,
            sjkr,
            sjkr2
        };

        //- Their names
        static const Enum<healedCohesionType> healedCohesionTypeNames;


    //- The inline kernel
    struct kernel
    :
        public cohesionModel::kernelBase
    {
        //- Cohesion of unbonded contacts
        healedCohesionType healed;

        //- Cohesion part of the normal force
        inline scalar normalForce
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            contactHistory& h
        ) const
        {
            if (h.bond == contactHistory::bondState::intact)
            {
                return -h.bondCohesionEnergyDensity*sjkr::contactArea(g);
            }

            switch (healed)
            {
                case healedCohesionType::sjkr:
                    return -c.cohesionEnergyDensity*sjkr::contactArea(g);
                case healedCohesionType::sjkr2:
                    return -c.cohesionEnergyDensity*sjkr2::contactArea(g);
                case healedCohesionType::none:
                    break;
            }
            return 0;
        }

        //- The contact opened: an intact bond breaks, for ever
        inline void separate(contactHistory& h) const
        {
            if (h.bond == contactHistory::bondState::intact)
            {
                h.bond = contactHistory::bondState::broken;
                h.bondCohesionEnergyDensity = 0;
            }
        }
    };


private:

    // Private Data

        //- Mean bond strength [N]
        const scalar meanTensileForce_;

        //- Relative strength distribution
        const bondStrengthDistribution distribution_;

        //- Cohesion of unbonded contacts
        const healedCohesionType healed_;


public:

    //- Runtime type information
    TypeName("cementedBond");


    // Constructors

        //- Construct from the contact law dictionary
        explicit cementedBond(const dictionary& dict);



    // Member Functions

        //- The inline kernel
        kernel makeKernel() const
        {
            kernel k;
            k.healed = healed_;
            return k;
        }

        //- Mean bond strength [N]
        scalar meanTensileForce() const
        {
            return meanTensileForce_;
        }

        //- The tensile strength of the bond between idI and idJ [N]
        scalar bondStrength(const label idI, const label idJ) const;

        //- Bond the touching, never bonded contact of particles idI and
        //  idJ: strength F_b, cohesion energy density chi_b
        virtual void makeBond
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const label idI,
            const label idJ,
            contactHistory& h
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
