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

#include "gnuplotFigure.H"
#include "Ostream.H"
#include "OSspecific.H"
#include "error.H"

#include <cstdlib>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::gnuplotFigure::terminal
(
    Ostream& os,
    const fileName& png,
    const label w,
    const label h
)
{
    os  << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {" << nl
        << "    set terminal pngcairo size " << w << "," << h
        << " font ',11'" << nl
        << "} else {" << nl
        << "    set terminal png size " << w << "," << h << nl
        << "}" << nl
        << "set output '" << png.name().c_str() << "'" << nl;
}


bool Foam::gnuplotFigure::run(const fileName& gp, const fileName& png)
{
    const std::string cmd =
        "cd '" + gp.path() + "' && gnuplot '" + gp.name() + "'";
    if (std::system(cmd.c_str()) == 0 && Foam::fileSize(png) > 0)
    {
        Info<< "plot                \"" << png.c_str() << "\";" << nl;
        return true;
    }

    // No empty or partial PNG left behind
    Foam::rm(png);
    WarningInFunction
        << "gnuplot failed (" << cmd.c_str() << "): no plot" << nl;
    return false;
}


// ************************************************************************* //
