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

#include "labTextTable.H"

#include <sstream>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::scalar Foam::labTextTable::velocityMax = 10;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::labTextTable::labTextTable(const fileName& file)
:
    is_(file),
    lineNo_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::labTextTable::blankOrComment(const std::string& line)
{
    const auto first = line.find_first_not_of(" \t\r");
    return
        first == std::string::npos || line[first] == '#'
     || line.compare(first, 2, "//") == 0;
}


bool Foam::labTextTable::next(DynamicList<std::string>& tokens)
{
    tokens.clear();
    string line;
    while (is_.getLine(line))
    {
        ++lineNo_;
        if (blankOrComment(line))
        {
            continue;
        }
        std::istringstream ls(line);
        std::string token;
        while (ls >> token)
        {
            tokens.append(token);
        }
        return true;
    }
    return false;
}


// ************************************************************************* //
