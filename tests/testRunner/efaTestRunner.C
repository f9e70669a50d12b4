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
    main() of every GoogleTest executable of the project (a static library,
    linked by each tests/<library>/ executable): initialises GoogleTest,
    builds a Foam::argList from what GoogleTest left of the command line,
    and makes OpenFOAM's fatal errors throw Foam::error so that tests can
    expect them (EXPECT_THROW(..., Foam::error)).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "error.H"

// OpenFOAM's Log macro clashes with GoogleTest
#undef Log
#include <gtest/gtest.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char* argv[])
{
    ::testing::InitGoogleTest(&argc, argv);

    Foam::argList::noBanner();
    Foam::argList::noParallel();
    Foam::argList::noCheckProcessorDirectories();
    Foam::argList args(argc, argv, false, false, false);

    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    return RUN_ALL_TESTS();
}


// ************************************************************************* //
