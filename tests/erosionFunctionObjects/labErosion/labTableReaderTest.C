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
    labTextTable and labTableReader (efaLabErosionCurve's first two input
    forms): comment and blank lines skipped with the line numbers of the
    file kept; per-channel times with '>T' and '-' averaged over the
    channels that eroded (paper Sec. 3.1) against rates by hand; a table
    with the wrong shape (a missing column, a zero velocity, a negative
    time, a (tau, rate) table whose "times" rise with the velocity)
    refused with a FatalError.

\*---------------------------------------------------------------------------*/

#include "labTableReader.H"
#include "labTextTable.H"
#include "OFstream.H"
#include "error.H"

#undef Log
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

//- Write text to a file in the working folder, return its name
fileName writeFile(const fileName& name, const std::string& text)
{
    {
        OFstream os(name);
        os  << text.c_str();
    }
    return name;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

TEST(labTextTable, skipsCommentsAndKeepsLineNumbers)
{
    const fileName f
    (
        writeFile
        (
            "labTextTable.dat",
            "# a comment\n\n  // another\n1 2\n\t\n3 >4 -\n"
        )
    );
    labTextTable t(f);
    ASSERT_TRUE(t.good());
    DynamicList<std::string> tokens;
    ASSERT_TRUE(t.next(tokens));
    EXPECT_EQ(t.lineNo(), 4);
    ASSERT_EQ(tokens.size(), 2);
    EXPECT_EQ(tokens[1], "2");
    ASSERT_TRUE(t.next(tokens));
    EXPECT_EQ(t.lineNo(), 6);
    ASSERT_EQ(tokens.size(), 3);
    EXPECT_EQ(tokens[1], ">4");
    EXPECT_EQ(tokens[2], "-");
    EXPECT_FALSE(t.next(tokens));

    EXPECT_FALSE(labTextTable("noSuchLabTable.dat").good());
}


TEST(labTableReader, perChannelTimesAgainstRatesByHand)
{
    // 1 mm in the mean time of the channels that eroded:
    // 0.6 m/s: 900 s only ('>1800' not eroded, '-' excluded):
    //     3.6e6*1e-3/900 = 4 mm/h
    // 1.0 m/s: (100 + 120)/2 = 110 s: 3600/110 mm/h
    // 1.2 m/s: (50 + 60 + 70)/3 = 60 s: 60 mm/h
    // 1.5 m/s: '>600' '>600' '-': no channel eroded, a bound, not a rate
    const fileName f
    (
        writeFile
        (
            "labTableReaderChannels.dat",
            "# U t1 t2 t3\n0.6 900 >1800 -\n1.0 100 120 -\n\n"
            "1.2 50 60 70\n1.5 >600 >600 -\n"
        )
    );
    const labTableReader table(f, 1e-3);
    const std::vector<efaLabRun>& runs = table.runs();
    ASSERT_EQ(label(runs.size()), 4);
    EXPECT_DOUBLE_EQ(runs[0].velocity(), 0.6);
    EXPECT_EQ(runs[0].nEroded(), 1);
    // rates by hand; 1e-12 relative: a few roundings of doubles
    EXPECT_NEAR(runs[0].rate(), 4.0, 4e-12);
    EXPECT_NEAR(runs[1].meanErosionTime(), 110.0, 1e-10);
    EXPECT_NEAR(runs[1].rate(), 3600.0/110.0, 1e-10);
    EXPECT_NEAR(runs[2].rate(), 60.0, 6e-11);
    EXPECT_FALSE(runs[3].resolved());
    // the bound: 1 mm over the mean of the T_i, 3600/600 = 6 mm/h
    EXPECT_NEAR(runs[3].rateUpperBound(), 6.0, 6e-12);

    // The protrusion scales the rates (2 mm: twice)
    const labTableReader thick(f, 2e-3);
    EXPECT_NEAR(thick.runs()[2].rate(), 120.0, 1.2e-10);
}


TEST(labTableReader, wrongShapesAreRefused)
{
    // a missing column on line 3
    EXPECT_THROW
    (
        labTableReader
        (
            writeFile("labTableReaderBad1.dat", "0.6 900 800\n# c\n1.0 100\n"),
            1e-3
        ),
        Foam::error
    );
    // velocity 0
    EXPECT_THROW
    (
        labTableReader
        (
            writeFile("labTableReaderBad2.dat", "0 900\n1.0 100\n"), 1e-3
        ),
        Foam::error
    );
    // a negative time, a word for a time
    EXPECT_THROW
    (
        labTableReader
        (
            writeFile("labTableReaderBad3.dat", "0.6 -900\n"), 1e-3
        ),
        Foam::error
    );
    EXPECT_THROW
    (
        labTableReader
        (
            writeFile("labTableReaderBad4.dat", "0.6 never\n"), 1e-3
        ),
        Foam::error
    );
    // only comments
    EXPECT_THROW
    (
        labTableReader(writeFile("labTableReaderBad5.dat", "# U t\n"), 1e-3),
        Foam::error
    );
    // a (tau [Pa], zdot [mm/h]) table: the "times" rise with the
    // "velocity" at all 3 pairs
    EXPECT_THROW
    (
        labTableReader
        (
            writeFile("labTableReaderBad6.dat", "1 10\n2 20\n3 30\n"), 1e-3
        ),
        Foam::error
    );
    // no file
    EXPECT_THROW(labTableReader("noSuchLabTable.dat", 1e-3), Foam::error);
}


// ************************************************************************* //
