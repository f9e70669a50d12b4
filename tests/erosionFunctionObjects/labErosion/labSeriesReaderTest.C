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
Description
    labSeriesReader (efaLabErosionCurve's third input form): a time series
    of two channels' surface heights in which Ch1 falls at 0.008 mm/s (1 mm
    at 125 s, known by construction) and Ch2 stays: Ch2 is a lower bound,
    the rate 1 mm/125 s; the same signal in m with lengthUnit 1 gives the
    same; heightColumns picks the columns; bad series refused.

\*---------------------------------------------------------------------------*/

#include "labSeriesReader.H"
#include "dictionary.H"
#include "IStringStream.H"
#include "OFstream.H"
#include "error.H"

#undef Log
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

//- t from 0 to 200 s (1 s), Ch1 = 10 - 0.008 t, Ch2 = 10 (x scale);
//  with extra, a first column of zeros after t
fileName writeSeries(const fileName& name, const scalar scale, bool extra)
{
    OFstream os(name);
    os.precision(12);
    os  << "# t h1 h2" << nl;
    for (label i = 0; i <= 200; ++i)
    {
        os  << i;
        if (extra)
        {
            os  << ' ' << 0;
        }
        os  << ' ' << scale*(10 - 0.008*i) << ' ' << scale*10 << nl;
    }
    return name;
}

dictionary parse(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(labSeriesReader, knownErosionTimeAndABound)
{
    writeSeries("labSeriesMm.dat", 1, false);
    writeSeries("labSeriesM.dat", 1e-3, false);
    writeSeries("labSeriesCols.dat", 1, true);
    const dictionary d
    (
        parse
        (
            "series ( { velocity 0.5; file \"labSeriesMm.dat\"; }"
            " { velocity 0.7; file \"labSeriesCols.dat\";"
            " heightColumns (3 4); } );"
        )
    );
    const labSeriesReader r(d, ".", 1e-3);
    ASSERT_EQ(label(r.runs().size()), 2);
    for (const efaLabRun& run : r.runs())
    {
        // Ch1 crosses 1 mm at 125 s (linear signal, linear interpolation:
        // exact but for rounding, 1e-9 relative); Ch2 never: a bound
        EXPECT_EQ(run.nEroded(), 1);
        EXPECT_NEAR(run.meanErosionTime(), 125.0, 125e-9);
        EXPECT_NEAR(run.rate(), 3.6e6*1e-3/125.0, 28.8e-9);
    }
    EXPECT_DOUBLE_EQ(r.runs()[1].velocity(), 0.7);

    // The same signal in m
    const labSeriesReader m
    (
        parse
        (
            "series ( { velocity 0.5; file \"labSeriesM.dat\"; } );"
            " lengthUnit 1;"
        ),
        ".", 1e-3
    );
    EXPECT_NEAR(m.runs()[0].meanErosionTime(), 125.0, 125e-9);

    // The signal in m read as mm (the default lengthUnit 1e-3): a drop of
    // 1.6e-6 m in 200 s, never 1 mm: no erosion, a bound
    const labSeriesReader wrong
    (
        parse("series ( { velocity 0.5; file \"labSeriesM.dat\"; } );"),
        ".", 1e-3
    );
    EXPECT_FALSE(wrong.runs()[0].resolved());
}


TEST(labSeriesReader, badSeriesAreRefused)
{
    writeSeries("labSeriesMm.dat", 1, false);
    // velocity out of (0, 10] m/s
    EXPECT_THROW
    (
        labSeriesReader
        (
            parse("series ( { velocity 20; file \"labSeriesMm.dat\"; } );"),
            ".", 1e-3
        ),
        Foam::error
    );
    // heightColumns naming the time column
    EXPECT_THROW
    (
        labSeriesReader
        (
            parse
            (
                "series ( { velocity 0.5; file \"labSeriesMm.dat\";"
                " heightColumns (1 2); } );"
            ),
            ".", 1e-3
        ),
        Foam::error
    );
    // times not increasing, a word, too few samples, no file
    {
        OFstream os("labSeriesBad1.dat");
        os  << "0 10 10\n2 9 10\n1 8 10\n";
    }
    {
        OFstream os("labSeriesBad2.dat");
        os  << "0 10 10\n1 x 10\n2 8 10\n";
    }
    {
        OFstream os("labSeriesBad3.dat");
        os  << "0 10 10\n1 9 10\n";
    }
    for (const char* f :
        {"labSeriesBad1.dat", "labSeriesBad2.dat", "labSeriesBad3.dat",
         "noSuchSeries.dat"})
    {
        EXPECT_THROW
        (
            labSeriesReader
            (
                parse
                (
                    "series ( { velocity 0.5; file \""
                  + std::string(f) + "\"; } );"
                ),
                ".", 1e-3
            ),
            Foam::error
        ) << f;
    }
}


// ************************************************************************* //
