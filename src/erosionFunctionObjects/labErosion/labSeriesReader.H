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
    Foam::labSeriesReader

Group
    grpErosionFunctionObjects

Description
    Reads the runs of one EFA specimen from time series of the surface
    heights of its channels (Ch1-Ch3), the third input form of
    efaLabErosionCurve: per run a velocity and a file of columns
    't h1 h2 h3' (t [s] increasing, from 0 or later; heights in lengthUnit
    m). The 1 mm erosion times are picked by erosionSignalAnalysis (FFTW
    Gaussian low-pass filter, paper Fig. 3a); a channel that never eroded
    the protrusion is a lower bound (the signal's duration), never a zero.
    Each run's times are written to the log.

    Checks: FatalIOError naming the entry and the dictionary (velocity in
    (0, labTextTable::velocityMax] m/s, lengthUnit positive, heightColumns
    from 2, the file opens); FatalError naming the file and the line (a
    token not a number, a missing column, times not increasing, fewer
    than 3 samples).

Usage
    The specimen's dictionary:
    \verbatim
    series
    (
        { velocity 0.35; file "run035.dat"; cutoffFrequency 2; }
    );
    lengthUnit  1e-3;
    \endverbatim

    \table
        Property        | Description                          | Default
        series          | per run: velocity [m/s], file        | required
        cutoffFrequency | per run: the low-pass cut-off [Hz]   | 0 (none)
        heightColumns   | per run: columns (1-based) of heights| all after t
        lengthUnit      | the files' length unit [m]           | 1e-3
    \endtable

    A relative file name is taken from the dictionary's folder (dir).

SourceFiles
    labSeriesReader.C

\*---------------------------------------------------------------------------*/

#ifndef labSeriesReader_H
#define labSeriesReader_H

#include "efaLabRun.H"
#include "fileName.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class dictionary;

/*---------------------------------------------------------------------------*\
                       Class labSeriesReader Declaration
\*---------------------------------------------------------------------------*/

class labSeriesReader
{
    // Private Data

        //- The runs, in the order of the series
        std::vector<efaLabRun> runs_;


    // Private Member Functions

        //- Read the runs of a time-series specimen
        static std::vector<efaLabRun> read
        (
            const dictionary& dict,
            const fileName& dir,
            const scalar protrusion
        );


public:

    // Constructors

        //- Read the series of dict (files relative to dir); protrusion:
        //  the thickness eroded in an erosion time [m]
        labSeriesReader
        (
            const dictionary& dict,
            const fileName& dir,
            const scalar protrusion
        );


    // Member Functions

        //- The runs
        const std::vector<efaLabRun>& runs() const
        {
            return runs_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
