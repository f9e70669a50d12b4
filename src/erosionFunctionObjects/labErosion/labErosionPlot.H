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
    Foam::labErosionPlot

Group
    grpErosionFunctionObjects

Description
    The figures of one EFA laboratory specimen (a labErosionReport):
    \<output\>Plot.dat (the eroding runs, the runs without erosion as
    bounds, the fit of Eq. 2, the boundaries of Briaud's charts), the
    gnuplot scripts \<output\>Curve.gp (rate on a log axis against tau,
    bounds as open down triangles with arrows, the fit) and
    \<output\>Category.gp (Briaud's two charts with the boundaries and the
    runs), and, if asked, their plots (.png) by gnuplot: a failed plot is
    removed with a warning. The category chart is plotted only if the
    report shows the categories.

Usage
    \verbatim
    labErosionPlot(report).write(output, runGnuplot);
    \endverbatim

SourceFiles
    labErosionPlot.C

\*---------------------------------------------------------------------------*/

#ifndef labErosionPlot_H
#define labErosionPlot_H

#include "labErosionReport.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class labErosionPlot Declaration
\*---------------------------------------------------------------------------*/

class labErosionPlot
{
    // Private Data

        //- The specimen's results
        const labErosionReport& report_;


public:

    // Constructors

        //- From the report (held by the caller)
        explicit labErosionPlot(const labErosionReport& report);


    // Member Functions

        //- Write the plot data and the scripts; with runGnuplot, the plots
        void write(const fileName& output, const bool runGnuplot) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
