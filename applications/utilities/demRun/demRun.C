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

Application
    demRun

Group
    grpDemCloud

Description
    DEM-only runner: reads the demCloud of any case with
    constant/demCloudProperties (the cloud at the start time, or its
    initialParticles table), advances it by T seconds (round(T/timeStep)
    DEM steps, evolve() in chunks of 1000) and writes it into the time
    folder of the DEM clock. Logs the wall time per particle-step (the DEM
    benchmark reads it), the contacts and the neighbour-list rebuilds.
    T = 0 writes the cloud read (e.g. an initialParticles table as a
    prepared specimen).

    It was efaPrepareSpecimen -run T.

Usage
    \b demRun [OPTION] T

    Options:
      - \par -noMesh  DEM only, no constant/polyMesh (no patch walls)

See also
    Foam::demCloud, efaPrepareSpecimen

\*---------------------------------------------------------------------------*/

#include "demCase.H"
#include "clockTime.H"
#include "demCloud.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("DEM-only run of T seconds of a demCloudProperties case");
    argList::validArgs.append("T");
    argList::addBoolOption("noMesh", "run without constant/polyMesh");

    #include "setRootCase.H"

    const scalar T = args.get<scalar>(1);
    if (!(T >= 0))
    {
        FatalErrorInFunction
            << "Argument T = " << T << ": the time to run [s] must be >= 0"
            << exit(FatalError);
    }

    #include "createTime.H"

    const autoPtr<polyMesh> meshPtr(demCase::readMesh(args, runTime));

    demCloud cloud(runTime, meshPtr.get());
    const scalar dt = cloud.deltaT();
    const label n = label(T/dt + 0.5);
    const label chunk = 1000;
    const label n0 = cloud.size();
    clockTime timer;
    for (label done = 0; done < n; done += chunk)
    {
        cloud.evolve(min(chunk, n - done));
    }
    const scalar wall = timer.elapsedTime();
    Info<< "demRun: DEM wall time " << wall << " s for "
        << n0 << " grains x " << n << " steps = "
        << 1e6*wall/max(scalar(n0)*n, scalar(1))
        << " us per particle-step; " << cloud.nContacts()
        << " contacts, " << cloud.nRebuilds() << " list rebuilds"
        << endl;
    runTime.setTime(cloud.time(), runTime.timeIndex() + 1);
    cloud.write();
    Info<< "demRun: ran " << n << " DEM steps to t = "
        << cloud.time() << " s; " << cloud.size() << " grains, "
        << cloud.nRemoved() << " removed; written to "
        << runTime.timeName() << nl << "End" << endl;

    return 0;
}


// ************************************************************************* //
