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
    Foam::labErosionReport

Group
    grpErosionFunctionObjects

Description
    The erosion curve of one EFA laboratory specimen from its runs
    (efaLabRun) and settings (labSettings): per run the Reynolds number,
    the Moody chart's friction factor and the wall shear stress (paper
    Eq. 1, tau = f rho v^2/8, moodyChart), the erosion rate or its upper
    bound '<B' (a run that did not erode: never a zero); the fit of the
    erosion law (paper Eq. 2, erosionCurveFit, tau_c within the data
    bounds) and Briaud's erosion category per run and of the soil
    (erosionCategory; "not determined" unless its boundaries are verified
    or showUnverified is set).

    Construction writes the keyword/value lines to the log; write() the
    tables \<output\>.dat (U, Re, f, tau, rate or '<B', mean erosion time,
    categories, the channels that eroded) and \<output\>Points.dat
    (efaErosionCurve's form: tau zdot, '<B' for bounds). The plots:
    labErosionPlot.

Usage
    \verbatim
    const labErosionReport report(name, runs, settings, categories, false);
    report.write(output);
    labErosionPlot(report).write(output, true);
    \endverbatim

SourceFiles
    labErosionReport.C

\*---------------------------------------------------------------------------*/

#ifndef labErosionReport_H
#define labErosionReport_H

#include "erosionCategory.H"
#include "erosionCurveFit.H"
#include "efaLabRun.H"
#include "labSettings.H"
#include "labelList.H"
#include "autoPtr.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class labErosionReport Declaration
\*---------------------------------------------------------------------------*/

class labErosionReport
{
    // Private Data

        //- The specimen's name
        const word name_;

        //- The runs (held by the caller)
        const std::vector<efaLabRun>& runs_;

        //- The settings (held by the caller)
        const labSettings& settings_;

        //- The category boundaries (held by the caller)
        const erosionCategory& categories_;

        //- Per run: Reynolds number, friction factor, shear stress [Pa],
        //  rate or its upper bound [mm/h]
        scalarList Re_, f_, tau_, rate_;

        //- Per run: is the rate an upper bound (no channel eroded)?
        boolList bound_;

        //- The fit of Eq. 2
        autoPtr<erosionCurveFit> fit_;

        //- Per eroding run: its category on the velocity and the stress
        //  chart (-1: not shown)
        labelList catU_, catTau_;

        //- Are the categories shown?
        bool showCategory_;


public:

    // Constructors

        //- Compute and log; showUnverified: show categories of
        //  boundaries not verified
        labErosionReport
        (
            const word& name,
            const std::vector<efaLabRun>& runs,
            const labSettings& settings,
            const erosionCategory& categories,
            const bool showUnverified
        );

        //- No copy construct
        labErosionReport(const labErosionReport&) = delete;

        //- No copy assignment
        void operator=(const labErosionReport&) = delete;


    // Member Functions

        // Access

            const word& name() const { return name_; }
            const std::vector<efaLabRun>& runs() const { return runs_; }
            const labSettings& settings() const { return settings_; }
            const erosionCategory& categories() const { return categories_; }
            const scalarList& tau() const { return tau_; }
            const scalarList& rate() const { return rate_; }
            const boolList& bound() const { return bound_; }
            const erosionCurveFit& fit() const { return *fit_; }
            bool showCategory() const { return showCategory_; }


        // Output

            //- Write \<output\>.dat and \<output\>Points.dat
            void write(const fileName& output) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
