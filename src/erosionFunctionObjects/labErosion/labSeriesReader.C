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

#include "labSeriesReader.H"
#include "labTextTable.H"
#include "erosionSignalAnalysis.H"
#include "dictionary.H"

#include <cmath>
#include <cstdlib>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::vector<Foam::efaLabRun> Foam::labSeriesReader::read
(
    const dictionary& dict,
    const fileName& dir,
    const scalar protrusion
)
{
    const scalar unit = dict.getOrDefault<scalar>("lengthUnit", 1e-3);
    if (!(unit > 0))
    {
        FatalIOErrorInFunction(dict)
            << "lengthUnit " << unit << ": must be positive [m]"
            << exit(FatalIOError);
    }
    const List<dictionary> series(dict.get<List<dictionary>>("series"));
    std::vector<efaLabRun> runs;
    forAll(series, r)
    {
        const dictionary& d = series[r];
        const scalar U = d.get<scalar>("velocity");
        if (!(U > 0) || U > labTextTable::velocityMax)
        {
            FatalIOErrorInFunction(dict)
                << "series " << r + 1 << ": velocity " << U << " m/s;"
                << " expected (0, " << labTextTable::velocityMax << "]"
                << exit(FatalIOError);
        }
        fileName f(d.get<fileName>("file"));
        f.expand();
        if (!f.isAbsolute())
        {
            f = dir/f;
        }
        const scalar fc = d.getOrDefault<scalar>("cutoffFrequency", 0);
        // the columns (1-based) of the channels' heights; default: all
        // after the time (e.g. (2 3 4) for an erosionMonitor.dat)
        const labelList columns
        (
            d.getOrDefault<labelList>("heightColumns", labelList())
        );
        for (const label c : columns)
        {
            if (c < 2)
            {
                FatalIOErrorInFunction(dict)
                    << "series " << r + 1 << ": heightColumns " << columns
                    << ": column 1 is the time, heights are in 2 or later"
                    << exit(FatalIOError);
            }
        }

        labTextTable is(f);
        if (!is.good())
        {
            FatalIOErrorInFunction(dict)
                << "series " << r + 1 << ": cannot open " << f
                << exit(FatalIOError);
        }
        DynamicList<scalar> t;
        List<DynamicList<scalar>> h;
        label nCol = 0;
        DynamicList<std::string> tokens;
        while (is.next(tokens))
        {
            const label lineNo = is.lineNo();
            DynamicList<scalar> v;
            for (const std::string& token : tokens)
            {
                char* end = nullptr;
                const double x = std::strtod(token.c_str(), &end);
                if (!end || *end != '\0' || !std::isfinite(x))
                {
                    FatalErrorInFunction
                        << f << " line " << lineNo << ": '" << token.c_str()
                        << "' is not a number (expected 't h1 h2 h3')"
                        << exit(FatalError);
                }
                v.append(x);
            }
            if (h.empty())
            {
                if (v.size() < 2)
                {
                    FatalErrorInFunction
                        << f << " line " << lineNo << ": expected columns"
                        << " t [s] and the heights of the channels"
                        << exit(FatalError);
                }
                nCol = v.size();
                h.setSize(columns.empty() ? v.size() - 1 : columns.size());
            }
            label need = nCol;
            for (const label c : columns)
            {
                need = max(need, c);
            }
            if (v.size() != nCol || v.size() < need)
            {
                FatalErrorInFunction
                    << f << " line " << lineNo << ": " << v.size()
                    << " columns, expected " << max(nCol, need)
                    << " (a missing column)" << exit(FatalError);
            }
            if (v[0] < 0 || (t.size() && !(v[0] > t.last())))
            {
                FatalErrorInFunction
                    << f << " line " << lineNo << ": time " << v[0]
                    << " s; times must be >= 0 and increasing"
                    << exit(FatalError);
            }
            t.append(v[0]);
            forAll(h, c)
            {
                h[c].append(unit*v[columns.empty() ? c + 1 : columns[c] - 1]);
            }
        }
        if (t.size() < 3)
        {
            FatalErrorInFunction
                << f << ": " << t.size() << " samples; a signal needs at"
                << " least 3" << exit(FatalError);
        }
        List<scalarList> heights(h.size());
        forAll(h, c)
        {
            heights[c] = h[c];
        }
        const erosionSignalAnalysis a
        (
            scalarList(t), heights, fc, protrusion
        );
        Info<< "// series " << f.name().c_str() << " at " << U << " m/s:";
        for (label c = 0; c < a.nChannels(); ++c)
        {
            Info<< " " << a.names()[c] << " ";
            if (a.eroded(c))
            {
                Info<< a.erosionTime(c) << " s";
            }
            else
            {
                Info<< "> " << a.erosionTimeLowerBound() << " s";
            }
        }
        Info<< nl;
        runs.push_back(efaLabRun(U, a));
    }
    return runs;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::labSeriesReader::labSeriesReader
(
    const dictionary& dict,
    const fileName& dir,
    const scalar protrusion
)
:
    runs_(read(dict, dir, protrusion))
{}


// ************************************************************************* //
