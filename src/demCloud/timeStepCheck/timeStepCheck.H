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
    Foam::timeStepCheck

Group
    grpDemCloud

Description
    The check of demCloud's DEM step against its grains and bonds.

    Rayleigh time of each grain (physics-references.md; LIGGGHTS
    check/timestep/gran):
    \f[
        T_R = \frac{\pi R \sqrt{\rho/G}}{0.1631\nu + 0.8766}
    \f]
    warning above 0.2 T_R, FatalIOError above T_R unless forceTimeStep.
    The Hertz contact time of two equal grains at 'characteristicVelocity'
    (Johnson 1985, t_c = 2.8683 (m*^2/(R* E*^2 v))^{1/5}) is reported,
    with a warning below 20 steps per contact.

    Bonds (parallelBond): per grain the sum of the squared angular
    frequencies of its intact bonds (cohesionModel::bondFrequencySqr),
    omega_max^2 its maximum; FatalIOError above the velocity-Verlet
    stability limit 2/omega_max unless forceTimeStep, a warning below 20
    steps per bond period 2 pi/omega_max.

Usage
    \table
        Property        | Description                         | Required | Default
        timeStep        | DEM step [s] (read by demCloud)     | yes |
        forceTimeStep   | accept a step above the limits      | no  | false
        characteristicVelocity | for the Hertz time [m/s]     | no  | 1
    \endtable

SourceFiles
    timeStepCheck.C

\*---------------------------------------------------------------------------*/

#ifndef timeStepCheck_H
#define timeStepCheck_H

#include "demGrains.H"
#include "neighbourList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class dictionary;
class contactLaw;

/*---------------------------------------------------------------------------*\
                        Class timeStepCheck Declaration
\*---------------------------------------------------------------------------*/

class timeStepCheck
{
    // Private Data

        //- Impact speed of the Hertz time report [m/s]
        const scalar characteristicVelocity_;

        //- Has the step been checked (since the last reset)?
        mutable bool checked_;


public:

    // Constructors

        //- Construct from the impact speed of the Hertz time [m/s]
        explicit timeStepCheck(const scalar characteristicVelocity);


    // Member Functions

        //- Impact speed of the Hertz time report [m/s]
        scalar characteristicVelocity() const
        {
            return characteristicVelocity_;
        }

        //- Has the step been checked?
        bool checked() const { return checked_; }

        //- Check again at the next evolve
        void reset() { checked_ = false; }

        //- Check the step deltaT of the cloud 'name' (settings dict)
        //  against the grains g and the intact bonds of pairs; logs,
        //  warns, FatalIOError (see Description)
        void check
        (
            const word& name,
            const dictionary& dict,
            const contactLaw& law,
            const demGrains& g,
            const UList<neighbourList::pairEntry>& pairs,
            const scalar deltaT
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
