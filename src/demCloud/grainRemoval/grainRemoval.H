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
    Foam::grainRemoval

Group
    grpDemCloud

Description
    The removal criteria of demCloud and their bookkeeping: a grain whose
    centre is outside the box 'bounds', or beyond 'distance' from 'origin'
    along 'direction', has left the DEM domain (eroded). The counts are
    logged and written, on the master, to
    postProcessing/<cloud>Removal/<start time>/removed.dat (time [s],
    count, mass [kg], total count, total mass [kg], grains in the cloud;
    12 digits), one row per removal.

Usage
    In constant/demCloudProperties:
    \verbatim
    removal
    {
        bounds      (1.2 0 -0.02) (1.4 0.05 0.05);
        origin      (1.3 0.025 0);  // downstream criterion
        direction   (1 0 0);
        distance    0.02;
    }
    \endverbatim

    \table
        Property  | Description                            | Required | Default
        bounds    | the box the grains must stay in [m]    | no  | none
        distance  | downstream distance criterion [m]      | no  | none
        origin    | its origin [m]                         | with distance |
        direction | its direction (normalised)             | with distance |
    \endtable

SourceFiles
    grainRemoval.C

\*---------------------------------------------------------------------------*/

#ifndef grainRemoval_H
#define grainRemoval_H

#include "boundBox.H"
#include "OFstream.H"
#include "autoPtr.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;
class dictionary;

/*---------------------------------------------------------------------------*\
                         Class grainRemoval Declaration
\*---------------------------------------------------------------------------*/

class grainRemoval
{
    // Private Data

        bool bounds_;
        boundBox box_;
        bool downstream_;
        vector origin_;
        vector direction_;
        scalar distance_;

        //- Grains removed, and their mass [kg], since the start
        label nRemoved_;
        scalar removedMass_;

        //- postProcessing/<cloud>Removal/<time>/removed.dat
        autoPtr<OFstream> filePtr_;


public:

    // Constructors

        //- Construct from the cloud's dictionary (its 'removal' entry)
        explicit grainRemoval(const dictionary& cloudDict);


    // Member Functions

        //- Is there a criterion?
        bool active() const { return bounds_ || downstream_; }

        //- Is a grain at x outside the domain?
        bool outside(const point& x) const
        {
            return
                (bounds_ && !box_.contains(x))
             || (downstream_ && ((x - origin_) & direction_) > distance_);
        }

        //- Flag the grains to keep; returns the number removed and their
        //  mass
        label select
        (
            const UList<vector>& x,
            const UList<scalar>& mass,
            boolList& keep,
            scalar& removedMass
        ) const;

        //- Count a removal of count grains of mass m at DEM time t; log
        //  it and write the row (the cloud has nInCloud grains after it)
        void record
        (
            const Time& runTime,
            const word& cloudName,
            const scalar t,
            const label count,
            const scalar m,
            const label nInCloud
        );

        //- Grains removed since the start (of this run or restart)
        label nRemoved() const { return nRemoved_; }

        //- Their mass [kg]
        scalar removedMass() const { return removedMass_; }

        //- Set the counts (restart)
        void setCounts(const label n, const scalar m)
        {
            nRemoved_ = n;
            removedMass_ = m;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
