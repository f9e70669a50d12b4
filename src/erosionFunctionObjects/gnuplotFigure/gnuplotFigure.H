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
    Foam::gnuplotFigure

Group
    grpErosionFunctionObjects

Description
    The two pieces every figure script of the erosion utilities shares:
    the terminal lines of a gnuplot script (pngcairo if the gnuplot has
    it, else png, and the output file), and running gnuplot on a script
    in its folder. A failed run (gnuplot missing, an error, an empty
    PNG) removes the PNG and warns: no empty or partial plot is left; the
    .dat and .gp files stay.

Usage
    \verbatim
    OFstream os(gp);
    gnuplotFigure::terminal(os, png, 900, 650);   // width, height [px]
    ...
    gnuplotFigure::run(gp, png);    // logs: plot "png";
    \endverbatim

SourceFiles
    gnuplotFigure.C

\*---------------------------------------------------------------------------*/

#ifndef gnuplotFigure_H
#define gnuplotFigure_H

#include "fileName.H"
#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Ostream;

/*---------------------------------------------------------------------------*\
                        Class gnuplotFigure Declaration
\*---------------------------------------------------------------------------*/

class gnuplotFigure
{
public:

    // Static Member Functions

        //- Write the terminal lines: a PNG of w x h pixels named png
        static void terminal
        (
            Ostream& os,
            const fileName& png,
            const label w,
            const label h
        );

        //- Run gnuplot on the script gp in its folder; true if png was
        //  written (logged), else png removed with a warning
        static bool run(const fileName& gp, const fileName& png);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
