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
\*---------------------------------------------------------------------------*/

#include "labErosionPlot.H"
#include "gnuplotFigure.H"
#include "OFstream.H"

#include <cmath>
#include <cstdlib>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::labErosionPlot::labErosionPlot(const labErosionReport& report)
:
    report_(report)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::labErosionPlot::write
(
    const fileName& output,
    const bool runGnuplot
) const
{
    const word& name = report_.name();
    const std::vector<efaLabRun>& runs = report_.runs();
    const labSettings& s = report_.settings();
    const erosionCategory& categories = report_.categories();
    const scalarList& tau = report_.tau();
    const scalarList& rate = report_.rate();
    const boolList& bound = report_.bound();
    const erosionCurveFit& fit = report_.fit();

    // Plot data: measured, bounds, fit curve, boundaries
    const fileName plotDat(output + "Plot.dat");
    scalar tauMax = 0, rateMin = GREAT, rateMax = 0;
    forAll(tau, i)
    {
        tauMax = max(tauMax, tau[i]);
        rateMin = min(rateMin, rate[i]);
        rateMax = max(rateMax, rate[i]);
    }
    tauMax *= 1.15;
    {
        OFstream os(plotDat);
        os.precision(8);
        os  << "# index 0: eroding runs (tau [Pa], zdot [mm/h], U [m/s])"
            << nl;
        label nMeasured = 0;
        for (label i = 0; i < label(runs.size()); ++i)
        {
            if (!bound[i])
            {
                os  << tau[i] << '\t' << rate[i] << '\t'
                    << runs[i].velocity() << nl;
                ++nMeasured;
            }
        }
        if (!nMeasured)
        {
            os  << "NaN\tNaN\tNaN" << nl;
        }
        os  << nl << nl
            << "# index 1: runs without erosion (tau, bound B, U)" << nl;
        label nB = 0;
        for (label i = 0; i < label(runs.size()); ++i)
        {
            if (bound[i])
            {
                os  << tau[i] << '\t' << rate[i] << '\t'
                    << runs[i].velocity() << nl;
                ++nB;
            }
        }
        if (!nB)
        {
            os  << "NaN\tNaN\tNaN" << nl;
        }
        os  << nl << nl << "# index 2: fit (tau, zdot)" << nl;
        if (fit.fitted())
        {
            const label m = 300;
            for (label j = 0; j <= m; ++j)
            {
                // geometric just above tau_c, where a log axis needs it
                const scalar t =
                    fit.tauC()
                  + (tauMax - fit.tauC())*std::pow(10.0, -4.0 + 4.0*j/m);
                os  << t << '\t' << fit.rate(t) << nl;
            }
        }
        else
        {
            os  << "NaN\tNaN" << nl;
        }
        for (const auto chart :
            {
                erosionCategory::chartType::velocity,
                erosionCategory::chartType::shearStress
            })
        {
            const FixedList<scalar, 2>& r = categories.range(chart);
            for (label b = 0; b < erosionCategory::nBoundaries; ++b)
            {
                os  << nl << nl << "# boundary " << b + 1 << " of the "
                    << erosionCategory::chartTypeNames[chart] << " chart"
                    << nl;
                for (label j = 0; j <= 20; ++j)
                {
                    const scalar x = r[0]*std::pow(r[1]/r[0], j/20.0);
                    os  << x << '\t'
                        << categories.boundaryRate(chart, b, x) << nl;
                }
            }
        }
    }

    // Erosion curve plot
    const fileName curveGp(output + "Curve.gp");
    const fileName curvePng(output + "Curve.png");
    {
        OFstream os(curveGp);
        gnuplotFigure::terminal(os, curvePng, 900, 650);
        const scalar yLow = std::pow(10.0, std::floor(std::log10(rateMin)) - 1);
        const scalar yHigh = std::pow(10.0, std::ceil(std::log10(rateMax)) + 1);
        os  << "set title 'Erosion curve of " << name.c_str()
            << " (EFA: 1 mm / mean erosion time; {/Symbol t} by Eq. 1,"
            << " D_h = "
            << labSettings::fixed(1e3*s.hydraulicDiameter, 1).c_str()
            << " mm)'" << nl
            << "set xlabel 'shear stress {/Symbol t} [Pa]'" << nl
            << "set ylabel 'erosion rate z'' [mm/h]'" << nl
            << "set logscale y" << nl
            << "set yrange [" << yLow << ":" << yHigh << "]" << nl
            << "set xrange [0:" << tauMax << "]" << nl
            << "set grid" << nl
            << "set key left top Left reverse box opaque" << nl
            << "plot '" << plotDat.name().c_str() << "' index 0 using 1:2"
            << " with points pt 7 ps 1.6 lc rgb 'black' "
            << (fit.nEroding() ? "title 'runs that eroded'" : "notitle")
            << ", \\" << nl
            << "    '' index 1 using 1:2:(0):(-0.6*$2) with vectors head"
            << " filled lw 1.5 lc rgb 'gray40' notitle, \\" << nl
            << "    '' index 1 using 1:2 with points pt 10 ps 2 lc rgb"
            << " 'gray40' "
            << (
                   fit.nBounds()
                 ? "title 'runs without erosion (z'' < 1 mm / T)'"
                 : "notitle"
               );
        if (fit.fitted())
        {
            os  << ", \\" << nl << "    '' index 2 using 1:2 with lines lw 2.5"
                << " lc rgb 'red' title 'Eq. 2 fit: {/Symbol t}_c = "
                << labSettings::fixed(fit.tauC(), 3).c_str() << " Pa, k = "
                << labSettings::fixed(fit.k(), 0).c_str()
                << " mm/h, {/Symbol q} = "
                << labSettings::fixed(fit.theta(), 2).c_str() << "'";
        }
        os  << nl;
    }

    // Category chart: two panels
    const fileName catGp(output + "Category.gp");
    const fileName catPng(output + "Category.png");
    {
        OFstream os(catGp);
        gnuplotFigure::terminal(os, catPng, 1300, 620);
        os  << "set multiplot layout 1,2 title \"Briaud's erosion categories"
            << " of " << name.c_str()
            << (categories.verified() ? "" : " (category boundaries NOT"
                " verified: placeholder values, see etc/briaudErosion"
                "Categories)")
            << "\"" << nl
            << "set logscale xy" << nl
            << "set format x '10^{%L}'" << nl
            << "set format y '10^{%L}'" << nl
            << "set yrange [0.1:1e5]" << nl
            << "set grid" << nl
            << "set key right bottom box opaque" << nl
            << "set ylabel 'erosion rate z'' [mm/h]'" << nl;
        for (const auto chart :
            {
                erosionCategory::chartType::velocity,
                erosionCategory::chartType::shearStress
            })
        {
            const bool isU = chart == erosionCategory::chartType::velocity;
            const FixedList<scalar, 2>& r = categories.range(chart);
            const label first = 3 + (isU ? 0 : erosionCategory::nBoundaries);
            os  << "unset label" << nl
                << "set xrange [" << r[0] << ":" << r[1] << "]" << nl
                << "set xlabel '"
                << (isU ? "mean velocity U [m/s]" : "shear stress {/Symbol t}"
                    " [Pa]") << "'" << nl;
            // Category labels between the boundaries, at the geometric
            // mean of the eroding runs' rates (where the reader looks)
            scalar zL = 1e3;
            {
                scalar sumLog = 0;
                label nLog = 0;
                forAll(rate, i)
                {
                    if (!bound[i])
                    {
                        sumLog += std::log(rate[i]);
                        ++nLog;
                    }
                }
                if (nLog)
                {
                    zL = min(max(std::exp(sumLog/nLog), 0.3), 3e4);
                }
            }
            scalarList xb(erosionCategory::nBoundaries);
            for (label b = 0; b < erosionCategory::nBoundaries; ++b)
            {
                // the line through (1, z1) and (10, z10) on log-log axes
                const scalar z1 = categories.boundaryRate(chart, b, 1.0);
                const scalar z10 = categories.boundaryRate(chart, b, 10.0);
                const scalar slope = std::log10(z10/z1);
                xb[b] = std::pow(10.0, std::log10(zL/z1)/slope);
            }
            for (label c = 1; c <= erosionCategory::nCategories; ++c)
            {
                const scalar lo = c == 1 ? r[0] : max(xb[c-2], r[0]);
                const scalar hi =
                    c == erosionCategory::nCategories
                  ? r[1] : min(xb[c-1], r[1]);
                const scalar xl = std::sqrt(lo*hi);
                if (hi > lo)
                {
                    os  << "set label '" << erosionCategory::romanNumeral(c)
                        << "' at " << xl << "," << zL
                        << " center font ',16' textcolor rgb '#555555'" << nl;
                }
            }
            os  << "plot ";
            for (label b = 0; b < erosionCategory::nBoundaries; ++b)
            {
                os  << "'" << plotDat.name().c_str() << "' index " << first + b
                    << " using 1:2 with lines lw 1.5 lc rgb '#1f77b4' "
                    << (b ? "notitle" : "title 'category boundaries'")
                    << ", \\" << nl << "    ";
            }
            os  << "'' index 0 using " << (isU ? "3" : "1") << ":2 with"
                << " points pt 7 ps 1.5 lc rgb 'red' "
                << (fit.nEroding() ? "title 'runs that eroded'" : "notitle")
                << ", \\" << nl
                << "    '' index 1 using " << (isU ? "3" : "1") << ":2 with"
                << " points pt 10 ps 1.8 lc rgb 'gray40' "
                << (
                       fit.nBounds()
                     ? "title 'no erosion (upper bound)'" : "notitle"
                   )
                << nl;
        }
        os  << "unset multiplot" << nl;
    }

    if (runGnuplot)
    {
        gnuplotFigure::run(curveGp, curvePng);
        if (report_.showCategory())
        {
            gnuplotFigure::run(catGp, catPng);
        }
    }
}


// ************************************************************************* //
