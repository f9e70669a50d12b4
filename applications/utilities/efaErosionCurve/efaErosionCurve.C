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

Application
    efaErosionCurve

Group
    grpErosionUtilities

Description
    Fits the erosion law (paper Eq. 2)
    \f[
        \dot z = k \left(\frac{\tau - \tau_c}{1\,\mathrm{Pa}}\right)^\theta
    \f]
    to a table of (tau [Pa], zdot [mm/h]) points, from EFA experiments or
    from a sweep of simulations (erosionCurveFit: Levenberg-Marquardt,
    standard errors from the Jacobian), and reads tau_c by Briaud's method
    (the stress at a threshold rate, default 1 mm/h). Prints OpenFOAM
    keyword/value lines (tauC, k, theta, their errors, ...), writes the
    points and the fitted curve to \<output\>.dat, a gnuplot script
    \<output\>.gp and the plot \<output\>.png.

    With fewer eroding points than the 3 parameters, or none, there is no
    fit: the utility says so (fitted no;) and prints the bounds of tau_c
    the points give.

    Input: whitespace-separated columns tau [Pa] and zdot [mm/h] (or more
    columns, the rate taken from -rateColumn), one point per line; lines
    starting with # or // and empty lines are skipped; zdot = 0 is a test
    without erosion (measured); zdot written "<B" is an unresolved point,
    the rate only bounded, zdot < B (the erosion monitor's point of a run in
    which no channel dropped 1 mm, B = 1 mm/t_run): left out of the least
    squares and of Briaud's interpolation, counted as non-eroding in the
    data bounds of tau_c, checked against the fit (boundsViolated), drawn
    as an open down triangle with an arrow down.

    Checks (FatalError, exit 1, nothing written, on any): at least 3
    points (the law's 3 parameters); every tau in (0, 1000] Pa (the
    stresses of erosion tests: EFA 0.1-100 Pa); every zdot >= 0 and every
    bound B > 0; and not a lab table of (velocity [m/s], time [s]): column
    1 all within 0.1-5 and either the rate column falling as column 1
    rises at every pair of at least 3 eroding points (an erosion rate
    rises with the stress, an erosion time falls with the velocity) or
    comment lines giving units "m/s" (the message then says how to convert: efaMoodyChart for the stress,
    3.6e6 drop/time for the rate). A failed gnuplot leaves no PNG.

Usage
    \b efaErosionCurve \<file\> [OPTIONS]

    Options:
      - \par -threshold \<mm/h\>
        Threshold rate of Briaud's reading (default 1)
      - \par -residual \<log|linear\>
        Residual of the fit (default log: multiplicative scatter)
      - \par -rateColumn \<N\>
        Column of the rates (default 2; the erosion monitor writes its
        descent rate in column 3)
      - \par -output \<name\>
        Output name (default: the input file name without extension,
        followed by "Fit")
      - \par -paper
        Also draw the paper's Table 2 curves (CC0, CC2, CC4)
      - \par -paperTable \<file\>
        Where those are (default \$EFADEMFOAM_PROJECT/etc/paperTable2)
      - \par -logScale
        Logarithmic rate axis (from 1 mm/h; points without erosion are not
        drawn)
      - \par -noPlot
        Do not run gnuplot (the .dat and .gp files are still written)

Note
    Over 500 lines: the header's documentation (80 lines) and one
    sequence (options, read and check the points, fit, log, table, gnuplot
    script); the fit is erosionCurveFit, the gnuplot terminal and run
    gnuplotFigure; the rest is this utility's own input and output.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "OFstream.H"
#include "IOstreams.H"
#include "erosionCurveFit.H"
#include "gnuplotFigure.H"
#include "MinMax.H"
#include "dictionary.H"

#include "boolList.H"
#include "OSspecific.H"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <algorithm>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- A law of the paper's Table 2
struct paperCurve
{
    word name;
    scalar tauC;    // Pa
    scalar k;       // mm/h
    scalar theta;   // -
};


//- The laws of the paper's Table 2, from the project's etc/paperTable2
//  (the one place they are kept), in the file's order
List<paperCurve> readPaperCurves(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot open the paper's Table 2: " << file << nl
            << "    (source the project's etc/bashrc, or give -paperTable)"
            << exit(FatalError);
    }
    const dictionary table(is);

    DynamicList<paperCurve> curves;
    for (const entry& e : table)
    {
        if (!e.isDict())
        {
            continue;
        }
        const dictionary& d = e.dict();
        curves.append
        (
            paperCurve
            {
                e.keyword(),
                d.getCheck<scalar>("tauC", scalarMinMax::ge(0)),
                d.getCheck<scalar>("k", scalarMinMax::ge(0)),
                d.getCheck<scalar>("theta", scalarMinMax::ge(SMALL))
            }
        );
    }
    return List<paperCurve>(curves);
}


//- Parse a number that is the whole token; an upper bound "<B" if
//  allowBound (sets isBound)
bool parseNumber
(
    const std::string& token,
    const bool allowBound,
    double& value,
    bool& isBound
)
{
    std::string t(token);
    isBound = false;
    if (allowBound && t.size() && t[0] == '<')
    {
        isBound = true;
        t.erase(0, 1);
    }
    if (t.empty())
    {
        return false;
    }
    char* end = nullptr;
    value = std::strtod(t.c_str(), &end);
    return end && *end == '\0' && std::isfinite(value);
}


//- Read the (tau, zdot) points of a table file (zdot "<B": an upper
//  bound), with the comment lines; FatalError on a malformed line
void readPoints
(
    const fileName& file,
    const label rateColumn,
    scalarList& tau,
    scalarList& rate,
    boolList& bound,
    string& comments
)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot open " << file << exit(FatalError);
    }

    DynamicList<scalar> t, r;
    DynamicList<bool> b;
    string line;
    label lineNo = 0;
    while (is.getLine(line))
    {
        ++lineNo;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos)
        {
            continue;
        }
        if (line[first] == '#' || line.compare(first, 2, "//") == 0)
        {
            comments += line + '\n';
            continue;
        }

        std::istringstream ls(line);
        DynamicList<std::string> tokens;
        std::string token;
        while (ls >> token)
        {
            tokens.append(token);
        }
        double a = 0, c = 0;
        bool aBound = false, cBound = false;
        if
        (
            tokens.size() < max(label(2), rateColumn)
         || !parseNumber(tokens[0], false, a, aBound)
         || !parseNumber(tokens[rateColumn - 1], true, c, cBound)
        )
        {
            FatalErrorInFunction
                << file << " line " << lineNo
                << ": expected numbers, tau [Pa] in column 1 and zdot"
                << " [mm/h] in column " << rateColumn << " (or its upper"
                << " bound '<zdot'), not '" << line.c_str() << "'"
                << exit(FatalError);
        }
        t.append(a);
        r.append(c);
        b.append(cBound);
    }

    tau.transfer(t);
    rate.transfer(r);
    bound = boolList(b);
}


//- Check that the points look like (tau [Pa], zdot [mm/h]): FatalError
//  naming the file and what is wrong otherwise
void checkPoints
(
    const fileName& file,
    const label rateColumn,
    const scalarList& tau,
    const scalarList& rate,
    const boolList& bound,
    const string& comments
)
{
    // Plausible stresses of an erosion test: the EFA's range is 0.1-100 Pa
    // (paper Sec. 2; Briaud et al. 2001), jet and flume tests stay below
    // 1000 Pa
    const scalar tauMax = 1000;

    if (tau.empty())
    {
        FatalErrorInFunction
            << file << ": no points (an empty table, or only comments):"
            << " expected lines 'tau [Pa]  zdot [mm/h]'" << exit(FatalError);
    }
    if (tau.size() < erosionCurveFit::nParameters)
    {
        FatalErrorInFunction
            << file << ": " << tau.size() << " point(s); the erosion law"
            << " has " << erosionCurveFit::nParameters << " parameters"
            << " (tau_c, k, theta): at least "
            << erosionCurveFit::nParameters << " points are needed"
            << exit(FatalError);
    }

    // A lab table of (velocity [m/s], erosion time [s]) fed by mistake:
    // every first column in 0.1-5 m/s and the second column falling as the
    // first rises (a time to erode falls with the velocity; an erosion
    // rate rises with the stress, paper Eq. 2), or headers naming them
    const std::string c(comments);
    const bool headerSaysLab = c.find("m/s") != std::string::npos;
    bool velocityLike = true;
    forAll(tau, i)
    {
        velocityLike = velocityLike && tau[i] >= 0.1 && tau[i] <= 5;
    }
    label nPairs = 0, nFalling = 0;
    forAll(tau, i)
    {
        for (label j = i + 1; j < tau.size(); ++j)
        {
            if
            (
                !bound[i] && !bound[j] && rate[i] > 0 && rate[j] > 0
             && tau[i] != tau[j]
            )
            {
                ++nPairs;
                nFalling += ((tau[j] - tau[i])*(rate[j] - rate[i]) < 0);
            }
        }
    }
    const bool secondFalls = nPairs >= 3 && nFalling == nPairs;
    if (velocityLike && (secondFalls || headerSaysLab))
    {
        FatalErrorInFunction
            << file << " looks like a lab table of (velocity [m/s], time"
            << " [s]), not (tau [Pa], zdot [mm/h]): column 1 is within"
            << " 0.1-5 (m/s) and "
            << (secondFalls
                ? "column " + std::to_string(rateColumn)
                + " falls as column 1 rises (an erosion rate rises with"
                " the stress)"
                : std::string("its comments give m/s")).c_str()
            << "." << nl
            << "    A lab table goes to 'efaLabErosionCurve -table "
            << file.name().c_str() << "' (stresses by paper Eq. 1, rates, the"
            << " fit and the figures), or convert it first: tau from the"
            << " velocity by 'efaMoodyChart -velocity U -hydraulicDiameter"
            << " D_h' (paper Eq. 1), zdot = 3.6e6 drop [m]/time [s] mm/h"
            << exit(FatalError);
    }

    forAll(tau, i)
    {
        if (!(tau[i] > 0) || tau[i] > tauMax)
        {
            FatalErrorInFunction
                << file << " point " << i + 1 << ": tau = " << tau[i]
                << " is not a shear stress of an erosion test (expected in"
                << " (0, " << tauMax << "] Pa in column 1)"
                << exit(FatalError);
        }
        if (rate[i] < 0 || (bound[i] && !(rate[i] > 0)))
        {
            FatalErrorInFunction
                << file << " point " << i + 1 << ": zdot = "
                << (bound[i] ? "<" : "") << rate[i] << " in column "
                << rateColumn << " is not an erosion rate (expected >= 0"
                << " mm/h, a bound '<B' with B > 0)" << exit(FatalError);
        }
    }
}


//- Sample a law on [0, tauMax] as a data block
void writeCurve
(
    OFstream& os,
    const string& title,
    const scalar tauMax,
    const scalar tauC,
    const scalar k,
    const scalar theta
)
{
    os  << "# " << title.c_str() << ": zdot = " << k << " ((tau - " << tauC
        << ")/1 Pa)^" << theta << nl
        << "# tau [Pa]\tzdot [mm/h]" << nl;
    // Evenly spaced over [0, tauMax], and geometrically spaced just above
    // tau_c, where the law rises steeply (visible on a log rate axis)
    DynamicList<scalar> taus;
    const label n = 400;
    for (label i = 0; i <= n; ++i)
    {
        taus.append(tauMax*i/n);
    }
    if (tauC > 0 && tauC < tauMax)
    {
        const label nNear = 60;
        const scalar span = tauMax - tauC;
        for (label i = 0; i <= nNear; ++i)
        {
            taus.append(tauC + span*std::pow(10.0, -6.0 + 6.0*i/nNear));
        }
    }
    std::sort(taus.begin(), taus.end());
    for (const scalar tau : taus)
    {
        os  << tau << '\t'
            << erosionCurveFit::rate(tau, tauC, k, theta) << nl;
    }
    os  << nl << nl;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fit the erosion law zdot = k ((tau - tau_c)/1 Pa)^theta (paper"
        " Eq. 2) to a table of tau [Pa] zdot [mm/h] points"
    );
    argList::noParallel();
    argList::noBanner();
    argList::noCheckProcessorDirectories();
    argList::addArgument("file", "table of tau [Pa] zdot [mm/h]");
    argList::addOption
    (
        "threshold", "mm/h", "Threshold rate of Briaud's reading (default 1)"
    );
    argList::addOption
    (
        "residual", "log|linear", "Residual of the fit (default log)"
    );
    argList::addOption("output", "name", "Output name (default <file>Fit)");
    argList::addBoolOption
    (
        "logScale",
        "Logarithmic rate axis (the experiment's rates beside simulated ones"
        " tens of times larger)"
    );
    argList::addOption
    (
        "rateColumn",
        "N",
        "Column of the rates (default 2; 3: the erosion monitor's descent"
        " rate)"
    );
    argList::addBoolOption("paper", "Draw the paper's Table 2 curves");
    argList::addOption
    (
        "paperTable",
        "file",
        "The paper's Table 2 (default $EFADEMFOAM_PROJECT/etc/paperTable2)"
    );
    argList::addBoolOption("noPlot", "Do not run gnuplot");

    argList args(argc, argv, false, false, false);

    const fileName file(args[1]);
    const scalar threshold = args.getOrDefault<scalar>("threshold", 1.0);
    const erosionCurveFit::residualType residual =
        erosionCurveFit::residualTypeNames.get
        (
            args.getOrDefault<word>("residual", "log")
        );
    const fileName output
    (
        args.getOrDefault<fileName>("output", file.lessExt() + "Fit")
    );

    scalarList tau, rate;
    boolList bound;
    string comments;
    const label rateColumn = args.getOrDefault<label>("rateColumn", 2);
    if (rateColumn < 2)
    {
        FatalErrorInFunction
            << "-rateColumn " << rateColumn << ": the rates are in column 2"
            << " or later (column 1 is tau)" << exit(FatalError);
    }
    readPoints(file, rateColumn, tau, rate, bound, comments);
    checkPoints(file, rateColumn, tau, rate, bound, comments);

    List<paperCurve> paperCurves;
    if (args.found("paper"))
    {
        fileName table
        (
            args.getOrDefault<fileName>
            (
                "paperTable", "$EFADEMFOAM_PROJECT/etc/paperTable2"
            )
        );
        table.expand();
        paperCurves = readPaperCurves(table);
    }

    const erosionCurveFit fit(tau, rate, bound, threshold, residual);

    // Keyword/value report (SI stresses, rates in mm/h)
    Info<< "points              " << fit.size() << ";" << nl
        << "erodingPoints       " << fit.nEroding() << ";" << nl
        << "ratesBounds         " << fit.nBounds() << ";   // points with"
        << " zdot < B: not measured, not fitted" << nl
        << "residualType        "
        << erosionCurveFit::residualTypeNames[residual] << ";" << nl
        << "fitted              " << (fit.fitted() ? "yes" : "no") << ";"
        << nl;
    if (!fit.message().empty())
    {
        Info<< "// " << fit.message().c_str() << nl;
    }
    if (fit.fitted())
    {
        Info<< "tauC                " << fit.tauC() << ";   // Pa" << nl;
        if (fit.hasErrors())
        {
            Info<< "tauCError           " << fit.tauCError() << ";   // Pa"
                << nl;
        }
        Info<< "k                   " << fit.k() << ";   // mm/h" << nl;
        if (fit.hasErrors())
        {
            Info<< "kError              " << fit.kError() << ";   // mm/h"
                << nl;
        }
        Info<< "theta               " << fit.theta() << ";" << nl;
        if (fit.hasErrors())
        {
            Info<< "thetaError          " << fit.thetaError() << ";" << nl;
        }
        if (fit.nBounds())
        {
            Info<< "boundsViolated      " << fit.nBoundsViolated()
                << ";   // rate bounds the fitted law exceeds" << nl;
        }
        Info<< "rmsResidual         " << fit.rmsResidual() << ";   // "
            << (residual == erosionCurveFit::residualType::log
                ? "ln(mm/h)" : "mm/h") << nl
            << "rmsRateResidual     " << fit.rmsRateResidual()
            << ";   // mm/h" << nl;
    }
    Info<< "tauCLowerBound      " << fit.tauCLowerBound() << ";   // Pa"
        << nl;
    if (fit.tauCUpperBound() >= 0)
    {
        Info<< "tauCUpperBound      " << fit.tauCUpperBound() << ";   // Pa"
            << nl;
    }
    Info<< "thresholdRate       " << threshold << ";   // mm/h" << nl;
    if (fit.fitted())
    {
        Info<< "tauCBriaudFit       " << fit.thresholdStressFit()
            << ";   // Pa, where the fitted law reaches thresholdRate" << nl;
    }
    {
        erosionCurveFit::boundType kind;
        const scalar t = fit.thresholdStressData(kind);
        const char* what =
            kind == erosionCurveFit::boundType::value ? "value"
          : kind == erosionCurveFit::boundType::upperBound ? "upperBound"
          : kind == erosionCurveFit::boundType::lowerBound ? "lowerBound"
          : "none";
        if (kind != erosionCurveFit::boundType::none)
        {
            Info<< "tauCBriaudData      " << t << ";   // Pa, from the points"
                << " (a " << what << ")" << nl;
        }
        Info<< "tauCBriaudDataKind  " << what << ";" << nl;
    }

    // Table: points, fitted curve, paper curves (gnuplot data blocks)
    scalar tauMax = 0;
    for (const scalar t : tau)
    {
        tauMax = max(tauMax, t);
    }
    tauMax = tauMax > 0 ? 1.1*tauMax : 1.0;

    const fileName datFile(output + ".dat");
    label nBlocks = 0;
    label boundBlock = -1;
    label fitBlock = -1;
    label paperBlock = -1;
    {
        OFstream os(datFile);
        os.precision(10);
        os  << "# efaErosionCurve: erosion curve of " << file.c_str() << nl
            << "# points [tau [Pa], zdot [mm/h]]" << nl
            << "# tau [Pa]\tzdot [mm/h]" << nl;
        forAll(tau, i)
        {
            if (!bound[i])
            {
                os  << tau[i] << '\t' << rate[i] << nl;
            }
        }
        os  << nl << nl;
        ++nBlocks;

        if (fit.nBounds())
        {
            os  << "# upper bounds of the rate (zdot < B: no channel"
                << " eroded in the run) [tau [Pa], B [mm/h]]" << nl
                << "# tau [Pa]\tB [mm/h]" << nl;
            forAll(tau, i)
            {
                if (bound[i])
                {
                    os  << tau[i] << '\t' << rate[i] << nl;
                }
            }
            os  << nl << nl;
            boundBlock = nBlocks++;
        }

        if (fit.fitted())
        {
            writeCurve
            (
                os, "fit", tauMax, fit.tauC(), fit.k(), fit.theta()
            );
            fitBlock = nBlocks++;
        }
        if (args.found("paper"))
        {
            paperBlock = nBlocks;
            for (const paperCurve& c : paperCurves)
            {
                writeCurve
                (
                    os, string(c.name + " (paper Table 2)"), tauMax, c.tauC,
                    c.k, c.theta
                );
                ++nBlocks;
            }
        }
    }
    Info<< "table               \"" << datFile.c_str() << "\";" << nl;

    // gnuplot script and plot
    const bool logScale = args.found("logScale");
    const fileName gpFile(output + ".gp");
    const fileName pngFile(output + ".png");
    {
        OFstream os(gpFile);
        os  << "# efaErosionCurve: plot of " << datFile.name().c_str() << nl;
        gnuplotFigure::terminal(os, pngFile, 900, 650);
        os  << "set xlabel 'shear stress {/Symbol t} [Pa]'" << nl;
        // Column 2: the EFA rates (1 mm over the erosion time); another
        // column (erosionMonitor's third): the descent rate of the surface,
        // a different measure, labelled as such
        if (rateColumn == 2)
        {
            os  << "set ylabel 'erosion rate z'' [mm/h]'" << nl
                << "set title 'Erosion curve z'' = k (({/Symbol t} - "
                << "{/Symbol t}_c)/1 Pa)^{/Symbol q}'" << nl;
        }
        else
        {
            os  << "set ylabel 'descent rate of the surface z''_d [mm/h]'"
                << nl
                << "set title 'Descent-rate curve z''_d = k (({/Symbol t} - "
                << "{/Symbol t}_c)/1 Pa)^{/Symbol q} (column "
                << rateColumn << ")'" << nl;
        }
        os
            << "set key left top Left reverse" << nl
            << "set grid" << nl
            << "set xrange [0:" << tauMax << "]" << nl
            << (logScale ? "set logscale y\nset yrange [1:*]" : "set yrange [0:*]")
            << nl
            << "plot '" << datFile.name().c_str()
            << "' index 0 using 1:2 with points pt 7 ps 1.5 lc rgb 'black'"
            << " title 'points'";
        if (boundBlock >= 0)
        {
            // An upper bound: an open down triangle at the bound with an
            // arrow down to 40 % of it (visible on either rate axis)
            os  << ", \\" << nl << "    '' index " << boundBlock
                << " using 1:2:(0):(-0.6*$2) with vectors head filled"
                << " lw 1.5 lc rgb 'gray40' notitle, \\" << nl
                << "    '' index " << boundBlock
                << " using 1:2 with points pt 10 ps 1.8 lc rgb 'gray40'"
                << " title 'upper bounds (no erosion in the run)'";
        }
        if (fitBlock >= 0)
        {
            std::ostringstream label;
            label.setf(std::ios::fixed);
            label.precision(3);
            label << "fit: {/Symbol t}_c = " << fit.tauC() << " Pa, k = ";
            label.precision(0);
            label << fit.k() << " mm/h, {/Symbol q} = ";
            label.precision(2);
            label << fit.theta();
            os  << ", \\" << nl << "    '' index " << fitBlock
                << " using 1:2 with lines lw 2.5 lc rgb 'red' title '"
                << label.str().c_str() << "'";
        }
        if (paperBlock >= 0)
        {
            const char* colours[] =
                {"#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
            forAll(paperCurves, i)
            {
                os  << ", \\" << nl << "    '' index " << paperBlock + i
                    << " using 1:2 with lines lw 1.5 dt 2 lc rgb '"
                    << colours[i % 5] << "' title '"
                    << paperCurves[i].name.c_str() << " (paper Table 2)'";
            }
        }
        os  << nl;
    }
    Info<< "gnuplotScript       \"" << gpFile.c_str() << "\";" << nl;

    if (!args.found("noPlot"))
    {
        gnuplotFigure::run(gpFile, pngFile);
    }

    Info<< endl;

    return 0;
}


// ************************************************************************* //
