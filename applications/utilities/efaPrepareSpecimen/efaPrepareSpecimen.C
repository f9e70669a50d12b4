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
    efaPrepareSpecimen

Group
    grpDemCloud

Description
    DEM-only preparation of the EFA specimen, paper Sec. 4.2:
    (a) grains with the sieve-table size distribution (default Ottawa
        20/30: 0.60-0.85 mm, D50 0.77 mm) generated on a jittered lattice
        in a box above the tube; the count from the tube cross-section,
        'height' and the target void ratio e:
        N = pi r^2 H / ((1 + e) <V_grain>);
    (b) pluviation under gravity, with the cohesion model of the cloud
        active, for 'settleTime';
    (c) removal of the grains outside the tube (above its top 'top', or
        radially outside);
    (d) the piston raises the pack until its top (highest grain top)
        protrudes 'protrusion' above 'top'.
    Reports the void ratio (between piston and top surface, the mean of
    the grain tops in the upper layer) and the coordination number, and
    writes the cloud into the start time folder. Without -noMesh a
    constant/polyMesh is read (for patch walls and cell indices).

    Also the DEM-only runner: with -run T it advances any
    demCloudProperties case by T seconds (no preparation), writing at the
    end.

Usage
    constant/demCloudProperties, beside the demCloud entries:
    \verbatim
    preparation
    {
        centre      (1.3 0.025 0);  // tube axis point at the tube top
        radius      5e-3;           // tube radius
        height      2.1e-3;         // specimen height for the count
        voidRatio   0.5;
        protrusion  1e-3;
        piston      piston;         // name of the piston wall
        pistonSpeed 0.05;           // [m/s]
        settleTime  0.06;           // [s]
        seed        1;
        sieve       ((0.60e-3 0) (0.71e-3 0.25) (0.77e-3 0.5) (0.85e-3 1));
    }
    \endverbatim
    sieve: (diameter, mass fraction passing), increasing.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "Random.H"
#include "Tuple2.H"
#include "mathematicalConstants.H"
#include "demCloud.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Number-weighted inverse CDF of a mass-based sieve table, tabulated
scalarList numberCdfDiameters
(
    const List<Tuple2<scalar, scalar>>& sieve,
    scalarList& cdf
)
{
    // Fine discretisation: number density ~ mass density / d^3
    const label nBins = 400;
    const scalar d0 = sieve.first().first();
    const scalar d1 = sieve.last().first();
    scalarList d(nBins + 1);
    cdf.setSize(nBins + 1);
    cdf[0] = 0;
    auto massPassing = [&](const scalar x)
    {
        for (label k = 1; k < sieve.size(); ++k)
        {
            if (x <= sieve[k].first())
            {
                const scalar t =
                    (x - sieve[k-1].first())
                   /(sieve[k].first() - sieve[k-1].first());
                return sieve[k-1].second()
                  + t*(sieve[k].second() - sieve[k-1].second());
            }
        }
        return sieve.last().second();
    };
    for (label b = 0; b <= nBins; ++b)
    {
        d[b] = d0 + (d1 - d0)*b/nBins;
    }
    for (label b = 1; b <= nBins; ++b)
    {
        const scalar dm = 0.5*(d[b] + d[b-1]);
        const scalar dMass = massPassing(d[b]) - massPassing(d[b-1]);
        cdf[b] = cdf[b-1] + dMass/pow3(dm);
    }
    const scalar total = cdf.last();
    for (scalar& c : cdf)
    {
        c /= total;
    }
    return d;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("EFA specimen preparation (paper Sec. 4.2), DEM only");
    argList::addBoolOption("noMesh", "run without constant/polyMesh");
    argList::addOption("run", "T", "DEM-only run for T s, no preparation");
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"

    autoPtr<polyMesh> meshPtr;
    if (!args.found("noMesh"))
    {
        meshPtr.reset
        (
            new polyMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion,
                    runTime.timeName(),
                    runTime,
                    IOobject::MUST_READ
                )
            )
        );
    }

    demCloud cloud(runTime, meshPtr.get());
    const scalar dt = cloud.deltaT();

    if (args.found("run"))
    {
        const scalar T = args.get<scalar>("run");
        const label n = label(T/dt + 0.5);
        const label chunk = 1000;
        for (label done = 0; done < n; done += chunk)
        {
            cloud.evolve(min(chunk, n - done));
        }
        runTime.setTime(cloud.time(), runTime.timeIndex() + 1);
        cloud.write();
        Info<< "efaPrepareSpecimen: ran " << n << " DEM steps to t = "
            << cloud.time() << " s; " << cloud.size() << " grains, "
            << cloud.nRemoved() << " removed; written to "
            << runTime.timeName() << nl << "End" << endl;
        return 0;
    }

    const dictionary& prep = cloud.dict().subDict("preparation");
    const vector centre(prep.get<vector>("centre"));
    const scalar radius = prep.get<scalar>("radius");
    const scalar height = prep.get<scalar>("height");
    const scalar e = prep.get<scalar>("voidRatio");
    const scalar protrusion = prep.lookupOrDefault<scalar>("protrusion", 1e-3);
    const word pistonName(prep.get<word>("piston"));
    const scalar pistonSpeed =
        prep.lookupOrDefault<scalar>("pistonSpeed", 0.05);
    const scalar settleTime = prep.lookupOrDefault<scalar>("settleTime", 0.06);
    const scalar rho = cloud.dict().lookupOrDefault<scalar>("density", 2650);
    const List<Tuple2<scalar, scalar>> sieve
    (
        prep.lookupOrDefault<List<Tuple2<scalar, scalar>>>
        (
            "sieve",
            List<Tuple2<scalar, scalar>>
            ({
                {0.60e-3, 0}, {0.71e-3, 0.25}, {0.77e-3, 0.5}, {0.85e-3, 1}
            })
        )
    );
    Random rnd(prep.lookupOrDefault<label>("seed", 1));

    const label pistoni = cloud.walls().findWall(pistonName);
    if (pistoni < 0)
    {
        FatalIOErrorInFunction(prep)
            << "Entry 'piston': no wall '" << pistonName << "' in walls "
            << cloud.walls().names() << exit(FatalIOError);
    }

    // (a) sizes and count
    scalarList cdf;
    const scalarList dTab(numberCdfDiameters(sieve, cdf));
    auto sampleD = [&]()
    {
        const scalar u = rnd.sample01<scalar>();
        label b = 1;
        while (b < cdf.size() - 1 && cdf[b] < u) ++b;
        const scalar t = (u - cdf[b-1])/max(cdf[b] - cdf[b-1], VSMALL);
        return dTab[b-1] + t*(dTab[b] - dTab[b-1]);
    };
    scalar meanV = 0;
    const label nSample = 100000;
    {
        Random r2(12345);
        for (label k = 0; k < nSample; ++k)
        {
            const scalar u = r2.sample01<scalar>();
            label b = 1;
            while (b < cdf.size() - 1 && cdf[b] < u) ++b;
            const scalar t = (u - cdf[b-1])/max(cdf[b] - cdf[b-1], VSMALL);
            const scalar d = dTab[b-1] + t*(dTab[b] - dTab[b-1]);
            meanV += constant::mathematical::pi*pow3(d)/6;
        }
        meanV /= nSample;
    }
    const scalar area = constant::mathematical::pi*sqr(radius);
    const label N = label(area*height/((1 + e)*meanV) + 0.5);
    const scalar dMax = sieve.last().first();
    Info<< "efaPrepareSpecimen: tube radius " << radius << " m, height "
        << height << " m, void ratio " << e << ", mean grain volume "
        << meanV << " m^3 -> " << N << " grains" << endl;

    // Lattice above the tube top
    const scalar a = 1.1*dMax;
    const scalar rIn = radius - 0.5*dMax - 0.05*dMax;
    DynamicList<vector> sites;
    const label nLattice = label(rIn/a);
    for (label layer = 0; sites.size() < N; ++layer)
    {
        for (label i = -nLattice; i <= nLattice; ++i)
        for (label j = -nLattice; j <= nLattice; ++j)
        {
            const vector p(i*a, j*a, 0);
            if (mag(p) <= rIn && sites.size() < N)
            {
                sites.append(centre + p + vector(0, 0, 0.5*a + layer*a));
            }
        }
    }
    for (const vector& s : sites)
    {
        const scalar jitter = 0.04*dMax;
        const vector dx
        (
            jitter*(2*rnd.sample01<scalar>() - 1),
            jitter*(2*rnd.sample01<scalar>() - 1),
            0
        );
        cloud.addParticle(s + dx, sampleD(), rho);
    }
    cloud.checkTimeStep();

    // (b) pluviation and packing
    const label chunk = 1000;
    const label nSettle = label(settleTime/dt + 0.5);
    for (label done = 0; done < nSettle; done += chunk)
    {
        cloud.evolve(min(chunk, nSettle - done));
        if ((done/chunk) % 10 == 0)
        {
            Info<< "  pluviation t = " << cloud.time() << " s, E_kin = "
                << cloud.kineticEnergy() << " J, contacts "
                << cloud.nContacts() << endl;
        }
    }

    // (c) remove the grains outside the tube
    {
        List<bool> out(cloud.size(), false);
        label nOut = 0;
        forAll(out, i)
        {
            const vector r(cloud.position()[i] - centre);
            if (r.z() > 0 || mag(vector(r.x(), r.y(), 0)) > radius)
            {
                out[i] = true;
                ++nOut;
            }
        }
        cloud.removeFlagged(out);
        Info<< "efaPrepareSpecimen: removed " << nOut << " grains outside "
            << "the tube; " << cloud.size() << " remain" << endl;
    }

    // (d) raise the pack with the piston
    auto packTop = [&]()
    {
        scalar top = -VGREAT;
        forAll(cloud.position(), i)
        {
            top = max(top, cloud.position()[i].z() + 0.5*cloud.diameter()[i]);
        }
        return top;
    };
    const scalar lift = centre.z() + protrusion - packTop();
    cloud.walls().setMotion(pistoni, pistonSpeed, max(lift, scalar(0)));
    const label nLift = label((max(lift, scalar(0))/pistonSpeed)/dt) + 20000;
    for (label done = 0; done < nLift; done += chunk)
    {
        cloud.evolve(min(chunk, nLift - done));
    }

    // Report: void ratio between the piston and the mean top of the
    // upper layer (grains whose top is within dMax of the highest)
    const scalar zPiston = cloud.walls().point(pistoni).z();
    const scalar zMaxTop = packTop();
    scalar sumTop = 0, Vs = 0;
    label nTop = 0;
    forAll(cloud.position(), i)
    {
        const scalar t = cloud.position()[i].z() + 0.5*cloud.diameter()[i];
        if (t > zMaxTop - dMax)
        {
            sumTop += t;
            ++nTop;
        }
        Vs += constant::mathematical::pi*pow3(cloud.diameter()[i])/6;
    }
    const scalar zTop = sumTop/max(nTop, label(1));
    const scalar Vt = area*(zTop - zPiston);
    Info<< nl << "efaPrepareSpecimen: specimen of " << cloud.size()
        << " grains" << nl
        << "    piston at z = " << zPiston << " m, top (mean of upper "
        << "layer) z = " << zTop << " m, highest grain top " << zMaxTop
        << " m" << nl
        << "    void ratio " << Vt/Vs - 1 << " (target " << e << ")" << nl
        << "    coordination number " << cloud.coordinationNumber()
        << " (grain contacts), " << cloud.coordinationNumber(true)
        << " (with walls)" << nl
        << "    kinetic energy " << cloud.kineticEnergy() << " J" << endl;

    cloud.setTime(runTime.value());
    cloud.write(runTime.timeName());
    Info<< "efaPrepareSpecimen: written to " << runTime.timeName()
        << "/lagrangian/" << "demCloud" << nl << "End" << endl;

    return 0;
}


// ************************************************************************* //
