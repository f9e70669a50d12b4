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

#include "labErosionReport.H"
#include "moodyChart.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::labErosionReport::labErosionReport
(
    const word& name,
    const std::vector<efaLabRun>& runs,
    const labSettings& settings,
    const erosionCategory& categories,
    const bool showUnverified
)
:
    name_(name),
    runs_(runs),
    settings_(settings),
    categories_(categories),
    Re_(runs.size()),
    f_(runs.size()),
    tau_(runs.size()),
    rate_(runs.size()),
    bound_(runs.size()),
    showCategory_(false)
{
    const labSettings& s = settings_;
    scalarList& Re = Re_;
    scalarList& f = f_;
    scalarList& tau = tau_;
    scalarList& rate = rate_;
    boolList& bound = bound_;
    for (label i = 0; i < label(runs.size()); ++i)
    {
        const scalar U = runs[i].velocity();
        Re[i] = U*s.hydraulicDiameter/s.nu;
        f[i] =
            moodyChart::frictionFactor
            (
                Re[i], s.roughness/s.hydraulicDiameter
            );
        tau[i] =
            moodyChart::wallShearStress
            (
                U, s.hydraulicDiameter, s.roughness, s.nu, s.rho
            );
        bound[i] = !runs[i].resolved();
        rate[i] = bound[i] ? runs[i].rateUpperBound() : runs[i].rate();
    }

    Info<< nl << "specimen            " << name << ";" << nl
        << "channel             \"" << s.channelName.c_str() << "\";" << nl
        << "hydraulicDiameter   " << s.hydraulicDiameter << ";   // m" << nl
        << "roughness           " << s.roughness << ";   // m ("
        << s.roughnessFrom << ")" << nl
        << "nu                  " << s.nu << ";   // m2/s ("
        << s.waterFrom << ")" << nl
        << "rho                 " << s.rho << ";   // kg/m3" << nl
        << "protrusion          " << s.protrusion << ";   // m" << nl
        << "thresholdRate       " << s.threshold << ";   // mm/h" << nl
        << "// U [m/s]  Re  f  tau [Pa]  zdot [mm/h]  mean t_e [s]  eroded"
        << nl;
    for (label i = 0; i < label(runs.size()); ++i)
    {
        Info<< "run " << i + 1 << "  " << runs[i].velocity() << "  " << Re[i]
            << "  " << f[i] << "  " << tau[i] << "  "
            << (bound[i] ? "<" : "") << rate[i] << "  ";
        if (bound[i])
        {
            Info<< "-";
        }
        else
        {
            Info<< runs[i].meanErosionTime();
        }
        Info<< "  " << runs[i].erodedChannels().c_str() << nl;
    }

    // Fit (erosionCurveFit: bounds are not rates)
    fit_.reset(new erosionCurveFit(tau, rate, bound, s.threshold));
    const erosionCurveFit& fit = *fit_;
    Info<< "erodingRuns         " << fit.nEroding() << ";" << nl
        << "rateBounds          " << fit.nBounds() << ";   // runs without"
        << " erosion: zdot < B, not zero" << nl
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
            Info<< "tauCError           " << fit.tauCError() << ";" << nl;
        }
        // The fit keeps tau_c between the data bounds; an optimum on a
        // bound (to 0.1 % of the interval) is not resolved by the data
        const scalar span = fit.tauCUpperBound() - fit.tauCLowerBound();
        const bool atBound =
            span > 0
         && (
                fit.tauC() - fit.tauCLowerBound() < 1e-3*span
             || fit.tauCUpperBound() - fit.tauC() < 1e-3*span
            );
        Info<< "tauCAtDataBound     " << (atBound ? "yes" : "no") << ";";
        if (atBound)
        {
            Info<< "   // the fit presses tau_c against a bound the runs"
                << " give: tau_c is not resolved, its error not meaningful";
        }
        Info<< nl;
        Info<< "k                   " << fit.k() << ";   // mm/h" << nl;
        if (fit.hasErrors())
        {
            Info<< "kError              " << fit.kError() << ";" << nl;
        }
        Info<< "theta               " << fit.theta() << ";" << nl;
        if (fit.hasErrors())
        {
            Info<< "thetaError          " << fit.thetaError() << ";" << nl;
        }
        Info<< "tauCBriaudFit       " << fit.thresholdStressFit()
            << ";   // Pa, where the fit reaches " << s.threshold << " mm/h"
            << nl;
        if (fit.nBounds())
        {
            Info<< "boundsViolated      " << fit.nBoundsViolated() << ";"
                << nl;
        }
    }
    Info<< "tauCLowerBound      " << fit.tauCLowerBound() << ";   // Pa"
        << nl;
    if (fit.tauCUpperBound() >= 0)
    {
        Info<< "tauCUpperBound      " << fit.tauCUpperBound() << ";   // Pa"
            << nl;
    }

    // Category per run and of the soil, on both charts
    labelList& catU = catU_;
    labelList& catTau = catTau_;
    for (label i = 0; i < label(runs.size()); ++i)
    {
        if (!bound[i])
        {
            catU.append
            (
                categories.category
                (
                    erosionCategory::chartType::velocity,
                    runs[i].velocity(),
                    rate[i]
                )
            );
            catTau.append
            (
                categories.category
                (
                    erosionCategory::chartType::shearStress, tau[i], rate[i]
                )
            );
        }
    }
    const label soilU = erosionCategory::soilCategory(catU);
    const label soilTau = erosionCategory::soilCategory(catTau);
    const char* note =
        categories.verified() ? "" : "   // boundaries NOT verified";
    // A category from boundaries nobody checked against the source is not
    // a result: it is shown only when asked for (-unverifiedCategories)
    showCategory_ =
        categories.verified() || showUnverified;
    const bool showCategory = showCategory_;
    if (!showCategory)
    {
        forAll(catU, k)
        {
            catU[k] = -1;
            catTau[k] = -1;
        }
    }
    for (const label pass : {0, 1})
    {
        if (!showCategory)
        {
            Info<< (pass ? "categoryShearStress " : "categoryVelocity    ")
                << "\"not determined\";   // the category boundaries are not"
                << " verified against Briaud (2008); -unverifiedCategories"
                << " shows the placeholder's" << nl;
            continue;
        }
        const label c = pass ? soilTau : soilU;
        Info<< (pass ? "categoryShearStress " : "categoryVelocity    ");
        if (c)
        {
            Info<< erosionCategory::romanNumeral(c) << ";   // "
                << erosionCategory::description(c) << note << nl;
        }
        else
        {
            Info<< "none;   // no run eroded" << nl;
        }
    }
    Info<< "categorySource      \"" << categories.source().c_str() << "\";"
        << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::labErosionReport::write(const fileName& output) const
{
    const word& name = name_;
    const std::vector<efaLabRun>& runs = runs_;
    const labSettings& s = settings_;
    const scalarList& Re = Re_;
    const scalarList& f = f_;
    const scalarList& tau = tau_;
    const scalarList& rate = rate_;
    const boolList& bound = bound_;
    const labelList& catU = catU_;
    const labelList& catTau = catTau_;

    // Tables
    const fileName dat(output + ".dat");
    {
        OFstream os(dat);
        os.precision(8);
        os  << "# efaLabErosionCurve: " << name.c_str() << " (channel "
            << s.channelName.c_str() << ", D_h " << s.hydraulicDiameter
            << " m, roughness " << s.roughness << " m, nu " << s.nu
            << " m2/s, rho " << s.rho << " kg/m3)" << nl
            << "# zdot '<B': no channel eroded, the rate is below B (not"
            << " zero); category 0: none (no erosion)" << nl
            << "# U [m/s]\tRe\tf\ttau [Pa]\tzdot [mm/h]\tmean t_e [s]"
            << "\tcategoryU\tcategoryTau\teroded" << nl;
        label k = 0;
        for (label i = 0; i < label(runs.size()); ++i)
        {
            os  << runs[i].velocity() << '\t' << Re[i] << '\t' << f[i]
                << '\t' << tau[i] << '\t' << (bound[i] ? "<" : "")
                << rate[i] << '\t';
            if (bound[i])
            {
                os  << "-\t0\t0";
            }
            else
            {
                os  << runs[i].meanErosionTime() << '\t';
                if (catU[k] < 0)
                {
                    os  << "-\t-";
                }
                else
                {
                    os  << catU[k] << '\t' << catTau[k];
                }
                ++k;
            }
            os  << '\t' << runs[i].erodedChannels().c_str() << nl;
        }
    }
    Info<< "table               \"" << dat.c_str() << "\";" << nl;

    const fileName pts(output + "Points.dat");
    {
        OFstream os(pts);
        os.precision(8);
        os  << "# " << name.c_str() << ": tau [Pa]  zdot [mm/h] ('<B': an"
            << " upper bound), for efaErosionCurve" << nl;
        for (label i = 0; i < label(runs.size()); ++i)
        {
            os  << tau[i] << '\t' << (bound[i] ? "<" : "") << rate[i] << nl;
        }
    }
    Info<< "points              \"" << pts.c_str() << "\";" << nl;
}


// ************************************************************************* //
