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
    Foam::labTableReader

Group
    grpErosionFunctionObjects

Description
    Reads the runs of one EFA specimen from a lab table, the first two
    input forms of efaLabErosionCurve:
      - 'U t' per run: the mean velocity [m/s] and the erosion time [s],
        '>T' for a run that did not erode within T s;
      - 'U t1 t2 t3' per run: per-channel erosion times, each t [s], '>T'
        (that channel did not erode within T s) or '-' (it did not erode;
        excluded, as the paper excludes them).
    Blank lines and '#' or '//' comments are skipped (labTextTable).

    Checks (FatalError naming the file, the line and the column): every
    velocity in (0, labTextTable::velocityMax] m/s; every time positive, a
    number, '>T' or '-'; every line with the same number of columns; at
    least one run. Then the form: with 3 or more pairs of eroding runs,
    times rising with the velocity at every pair are refused (an erosion
    time falls as the velocity rises: a (stress or velocity, rate) table
    fed by mistake).

Usage
    \verbatim
    const labTableReader table(file, protrusion);   // [m], EFA: 1e-3
    const std::vector<efaLabRun>& runs = table.runs();
    \endverbatim

SourceFiles
    labTableReader.C

\*---------------------------------------------------------------------------*/

#ifndef labTableReader_H
#define labTableReader_H

#include "efaLabRun.H"
#include "fileName.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class labTableReader Declaration
\*---------------------------------------------------------------------------*/

class labTableReader
{
    // Private Data

        //- The runs, in the order of the file
        std::vector<efaLabRun> runs_;


    // Private Member Functions

        //- Read the table; FatalError naming file and line
        static std::vector<efaLabRun> read
        (
            const fileName& file,
            const scalar protrusion
        );

        //- Refuse a table that is not (velocity, time): with 3 or more
        //  eroding runs, the erosion time must not rise with the velocity
        //  at every pair
        static void checkForm
        (
            const fileName& file,
            const std::vector<efaLabRun>& runs
        );


public:

    // Constructors

        //- Read file; protrusion: the thickness eroded in an erosion
        //  time [m]
        labTableReader(const fileName& file, const scalar protrusion);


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
