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
    Foam::wallShearFluctuation

Group
    grpDemCoupling

Description
    Near-bed stochastic forcing by the fluctuating wall shear stress of the
    turbulent channel (the sweeps and ejections of the near-wall region): the
    drag coefficient of the exposed grains (centres inside 'bounds') is
    multiplied by
    \f[
        f(t) = \max(0, 1 + r(t))
    \f]
    with r an Ornstein-Uhlenbeck process (Gaussian, zero mean) of standard
    deviation sigma_r and integral time scale T, i.e. autocorrelation
    exp(-|s|/T), advanced exactly once per CFD step deltaT:
    \f[
        r_0 = \sigma_r \xi_0, \quad
        r_n = a r_{n-1} + \sigma_r \sqrt{1 - a^2}\, \xi_n, \quad
        a = e^{-\Delta t/T}
    \f]
    (xi_n independent standard normal variates). The drag of a grain goes
    with the square of the near-bed velocity, as the wall shear stress does,
    so a drag factor of tau_w/mean(tau_w) = 1 + r is the shear stress's
    fluctuation applied to the grains. The same r for the whole region: the
    near-wall structures are about 1000 wall units long and their streaks
    100 wall units apart (Kline et al. 1967, J. Fluid Mech. 30:741; not
    checked against the original here), 4-10 mm
    at the EFA's friction velocities 0.01-0.026 m/s, about the specimen's
    10 mm: one value over the specimen is a simplification at the higher
    stresses.

    Sources of the two parameters:
    - sigma_r = relativeRms = 0.4 (default): the rms of the wall shear
      stress over its mean, about 0.4 (Alfredsson, Johansson, Haritonidis &
      Eckelmann 1988, Phys. Fluids 31(5):1026-1033). Checked here against
      the stored abstract of the MEMS wall-sensor measurements of KTH and
      Chalmers (ICTAM 2004, R_theta 1000-15000): "the limiting value of
      turbulence intensity at the wall was found to range between 0.3 and
      0.5 with an appropriate approximation being the 0.4 value that is
      quoted in most literature"; the 1988 paper itself was not read.
    - T = timeScalePlus nu/u_tau^2, timeScalePlus = 100 (default): the
      period of the bursts (ejection-sweep cycles) in wall units, of order
      100 (Kim, Kline & Reynolds 1971, J. Fluid Mech. 50:133-160; that the
      period scales with the inner variables: Blackwelder & Haritonidis
      1983, J. Fluid Mech. 132:87-103). Not checked against the originals
      (not in the stored references); the stored wavelet burst-detection
      study found the time between events to scale with inner variables
      near the wall. The integral time scale of tau_w' itself is shorter
      than the burst period; T+ = 100 is the upper of the plausible
      memories and a parameter of the sweeps, not a measured fact. Or T
      given directly (timeScale).
    The measured distribution of tau_w is skewed towards high values; r
    here is Gaussian (a simplification), clipped so that f >= 0 (with
    sigma_r = 0.4, 1 + r < 0 in 0.6 % of the steps; the clipping raises the
    mean of f by 0.08 %).

    The random numbers: a Mersenne twister (std::mt19937_64) seeded with
    'seed', two per step, normal variates by Box-Muller (the cosine branch
    only, so that every step uses the same two numbers: the value of step n
    is a function of (seed, n, deltaT) alone). Restart: attached to the Time
    (as demFluidCoupling selects it), the model writes its state with the
    fields at every write time, \<time\>/uniform/nearBedForcing/
    wallShearFluctuation (uniformState: the time index, the step,
    r at 17 digits, the seed and the generator's state as its 313 numbers),
    and at a restart from that time reads it and continues from there: the
    values of the uninterrupted run, bit for bit, without drawing the
    sequence again. Without the state (a time written by an older version,
    another seed or step) the process is replayed from its seed to the time
    index of the restart (O(time index), microseconds per step; the log says
    which); with another deltaT the replay gives another realisation.

Usage
    \verbatim
    coupling
    {
        nearBedForcing  wallShearFluctuation;

        wallShearFluctuationCoeffs
        {
            bounds          (1.29 0.015 0) (1.31 0.035 0.004);
            frictionVelocity 0.0124;    // u_tau [m/s] (or timeScale)
            relativeRms     0.4;
            timeScalePlus   100;
            seed            0;
        }
    }
    \endverbatim

    \table
        Property      | Description                        | Required | Default
        bounds        | box of the exposed grains' centres [m] | yes |
        frictionVelocity | u_tau [m/s], T from wall units  | if no timeScale |
        timeScale     | integral time scale T [s]          | no | T+ nu/u_tau^2
        timeScalePlus   | T in wall units                    | no       | 100
        relativeRms     | sigma_r, rms(tau_w)/mean(tau_w)    | no       | 0.4
        seed            | seed of the random numbers         | no       | 0
    \endtable

SourceFiles
    wallShearFluctuation.C

\*---------------------------------------------------------------------------*/

#ifndef wallShearFluctuation_H
#define wallShearFluctuation_H

#include "nearBedForcingModel.H"
#include "boundBox.H"
#include "uniformState.H"

#include <random>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class wallShearFluctuation Declaration
\*---------------------------------------------------------------------------*/

class wallShearFluctuation
:
    public nearBedForcingModel
{
    // Private Data

        //- Box of the exposed grains' centres [m]
        const boundBox bounds_;

        //- rms of r [-]
        const scalar sigma_;

        //- Integral time scale T [s]
        scalar timeScale_;

        //- Seed of the random numbers
        const label seed_;

        //- The random numbers
        std::mt19937_64 engine_;

        //- Time index of r_ (-1: none drawn yet)
        label index_;

        //- CFD step of the sequence [s]
        scalar deltaT_;

        //- r at index_
        scalar r_;

        //- Steps of the process drawn since the construction (the cost of
        //  positioning the sequence: a replay draws every step from 0)
        label nDrawn_;

        //- The Time the state is written with (none: not attached)
        const objectRegistry* runTimePtr_;

        //- The restart state, written with the fields
        autoPtr<uniformState> statePtr_;


    // Private Member Functions

        //- The next standard normal variate (two numbers of the engine)
        scalar normal();

        //- Start the sequence again at index 0 for steps of deltaT
        void reset(const scalar deltaT);


public:

    //- Runtime type information
    TypeName("wallShearFluctuation");


    // Constructors

        //- Construct from the coupling dictionary and the viscosity [m2/s]
        wallShearFluctuation(const dictionary& dict, const scalar nu);


    //- Destructor
    virtual ~wallShearFluctuation() = default;


    // Member Functions

        //- Active
        virtual bool active() const
        {
            return true;
        }

        //- Whether x is inside bounds
        virtual bool exposed(const point& x) const;

        //- r of the step of this time index, for steps of deltaT [s]
        scalar fluctuation(const label timeIndex, const scalar deltaT);

        //- max(0, 1 + r)
        virtual scalar factor(const label timeIndex, const scalar deltaT);

        //- Attach to the Time: the state written with the fields
        virtual void attach(const objectRegistry& runTime);

        //- Continue the sequence from the state written at this time, or
        //  replay it from the seed (no state); the log says which
        virtual void restart(const scalar time, const label timeIndex);

        //- Write the state (seed, time index, step, r, the generator) as
        //  dictionary entries, at the stream's precision (17 digits for
        //  an exact restart: uniformState sets it)
        void writeState(Ostream& os) const;

        //- Continue from a state written by writeState; false (and the
        //  sequence unchanged) if it is of another seed, or has nothing
        //  drawn
        bool readState(const dictionary& dict);

        //- Steps of the process drawn since the construction
        label nDrawn() const
        {
            return nDrawn_;
        }

        //- The integral time scale T [s]
        scalar timeScale() const
        {
            return timeScale_;
        }

        //- The rms of r
        scalar relativeRms() const
        {
            return sigma_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
