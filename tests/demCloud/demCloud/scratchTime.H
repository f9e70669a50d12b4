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
    Helper of the demCloud unit tests: a Time in a clean scratch case
    <cwd>/<root>/<caseName> (no cloud left in a time folder by an earlier
    run), one per case name for the whole test run.

\*---------------------------------------------------------------------------*/

#ifndef scratchTime_H
#define scratchTime_H

#include "Time.H"
#include "OSspecific.H"
#include "HashPtrTable.H"

namespace Foam
{
namespace testClouds
{

inline Time& scratchTime(const word& root, const word& caseName)
{
    static HashPtrTable<Time> times;
    const word key(root + ":" + caseName);
    if (!times.found(key))
    {
        const fileName rootDir(cwd()/root);
        if (isDir(rootDir/caseName))
        {
            rmDir(rootDir/caseName);
        }
        mkDir(rootDir/caseName/"constant");
        times.set
        (
            key,
            new Time(rootDir, caseName, "system", "constant", false, false)
        );
    }
    return *times[key];
}

} // End namespace testClouds
} // End namespace Foam

#endif

// ************************************************************************* //
