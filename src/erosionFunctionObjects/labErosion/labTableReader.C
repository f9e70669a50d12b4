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

#include "labTableReader.H"
#include "labTextTable.H"
#include "error.H"

#include <cmath>
#include <cstdlib>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::vector<Foam::efaLabRun> Foam::labTableReader::read
(
    const fileName& file,
    const scalar protrusion
)
{
    labTextTable is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot open the lab table " << file << exit(FatalError);
    }

    std::vector<efaLabRun> runs;
    label nColumns = -1;
    label firstLine = 0;
    DynamicList<std::string> tokens;
    while (is.next(tokens))
    {
        const label lineNo = is.lineNo();
        if (nColumns < 0)
        {
            nColumns = tokens.size();
            firstLine = lineNo;
            if (nColumns < 2)
            {
                FatalErrorInFunction
                    << file << " line " << lineNo << ": one column; expected"
                    << " 'U t' (velocity [m/s], erosion time [s]) or"
                    << " 'U t1 t2 t3' (per channel)" << exit(FatalError);
            }
        }
        else if (label(tokens.size()) != nColumns)
        {
            FatalErrorInFunction
                << file << " line " << lineNo << ": " << tokens.size()
                << " columns, line " << firstLine << " has " << nColumns
                << " (a missing or extra column: every run needs the"
                << " velocity and " << nColumns - 1 << " time(s); write '-'"
                << " or '>T' for a channel that did not erode)"
                << exit(FatalError);
        }

        char* end = nullptr;
        const scalar U = std::strtod(tokens[0].c_str(), &end);
        if (!end || *end != '\0' || !std::isfinite(U))
        {
            FatalErrorInFunction
                << file << " line " << lineNo << ": column 1 '"
                << tokens[0].c_str() << "' is not a velocity [m/s]"
                << exit(FatalError);
        }
        if (!(U > 0) || U > labTextTable::velocityMax)
        {
            FatalErrorInFunction
                << file << " line " << lineNo << ": velocity " << U
                << " m/s; an EFA run has a mean velocity in (0, "
                << labTextTable::velocityMax << "] m/s (column 1)"
                << exit(FatalError);
        }

        List<efaLabRun::channelState> state(nColumns - 1);
        scalarList time(nColumns - 1);
        for (label c = 1; c < nColumns; ++c)
        {
            if (!efaLabRun::parseTime(tokens[c], state[c-1], time[c-1]))
            {
                FatalErrorInFunction
                    << file << " line " << lineNo << " column " << c + 1
                    << ": '" << tokens[c].c_str() << "' is not an erosion"
                    << " time: expected t [s], '>T' (no erosion within T s)"
                    << " or '-' (no erosion)" << exit(FatalError);
            }
            if
            (
                state[c-1] != efaLabRun::channelState::notEroding
             && !(time[c-1] > 0)
            )
            {
                FatalErrorInFunction
                    << file << " line " << lineNo << " column " << c + 1
                    << ": time " << time[c-1] << " s; an erosion time must"
                    << " be positive" << exit(FatalError);
            }
        }
        runs.push_back(efaLabRun(U, state, time, protrusion));
    }

    if (runs.empty())
    {
        FatalErrorInFunction
            << file << ": no runs (empty, or only comments); expected lines"
            << " 'U t' or 'U t1 t2 t3'" << exit(FatalError);
    }
    return runs;
}


void Foam::labTableReader::checkForm
(
    const fileName& file,
    const std::vector<efaLabRun>& runs
)
{
    label nPairs = 0, nRising = 0;
    for (label i = 0; i < label(runs.size()); ++i)
    {
        for (label j = i + 1; j < label(runs.size()); ++j)
        {
            if
            (
                runs[i].resolved() && runs[j].resolved()
             && runs[i].velocity() != runs[j].velocity()
            )
            {
                ++nPairs;
                nRising +=
                    (runs[j].velocity() - runs[i].velocity())
                   *(runs[j].meanErosionTime() - runs[i].meanErosionTime())
                  > 0;
            }
        }
    }
    if (nPairs >= 3 && nRising == nPairs)
    {
        FatalErrorInFunction
            << file << ": the erosion times rise with the velocity at every"
            << " pair of runs; an erosion time falls as the velocity rises."
            << nl << "    Is this a table of (stress or velocity, erosion"
            << " rate)? A (tau [Pa], zdot [mm/h]) table goes to"
            << " efaErosionCurve; this tool reads 'U [m/s] t [s]'."
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::labTableReader::labTableReader
(
    const fileName& file,
    const scalar protrusion
)
:
    runs_(read(file, protrusion))
{
    checkForm(file, runs_);
}


// ************************************************************************* //
