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
        in the funnel above the tube (the tube wall is extended upwards
        to 'funnelHeight' during the preparation); the count is
        'overfill' times the count of the target void ratio e in the
        cavity of depth 'height' between the piston and the tube top:
        \f[
            N = f_{over} \frac{\pi r^2 H}{(1 + e) \langle V_g \rangle}
        \f]
    (b) pluviation under gravity with the contact parameters of the
        'pluviation' sub-dictionary (default: friction 0, rolling
        friction 0, no cohesion: the densest packing that gravity
        deposition of spheres reaches), until every grain is slower than
        'settleSpeed';
    (c) removal of the grains whose centre is outside the tube (above the
        tube top or radially outside): the tube top strikes the surface
        off flat;
    (d) the full contact law of demCloudProperties (friction, cohesion)
        is switched on and the pack re-settled; the piston then raises
        the pack until the mean top surface (the mean over square
        columns of width D50 of the highest grain top) is 'protrusion'
        above the tube top (repeated until within 'protrusionTolerance');
    (e) with cohesionModel cementedBond, the MICP treatment of the raised
        specimen: every pair of grains touching now
        is cemented with its own bond strength (cementedBond.H), and the
        pack re-settled under the bonds' pull.

    Reported (and written to <case>/postProcessing/efaPrepareSpecimen/
    specimen.dat): the void ratio of the whole specimen (cylinder between
    the piston and the mean top surface) and of its interior (Monte-Carlo
    estimate, points farther than D50 from the tube wall, the piston and
    the mean top surface), the coordination number (all grains, and the
    interior grains), the top surface (mean, min, max over the columns),
    the grains below the piston or outside the tube.

    The cloud (grains at rest, the piston position in
    uniform/demCloud/demCloudState) is written into the start time folder,
    where efaDemFoam reads it; a cloud already there is replaced. The
    'removal' entry of demCloudProperties is ignored during the
    preparation. Without -noMesh the case's constant/polyMesh is read (for
    patch walls such as the channel bottom, and the cell indices of the
    written positions), so the utility runs inside a copy of the coupled
    case.

    With -run T it is the DEM-only runner: it advances any
    demCloudProperties case by T seconds (no preparation) and writes.

Usage
    \b efaPrepareSpecimen [OPTION]

    Options:
      - \par -noMesh  DEM only, no constant/polyMesh (no patch walls)
      - \par -run T   DEM-only run of T seconds instead of the preparation

    constant/demCloudProperties, beside the demCloud entries:
    \verbatim
    preparation
    {
        centre      (1.3 0.025 0);  // tube axis point at the tube top
        radius      5e-3;           // tube radius
        height      2.5e-3;         // cavity depth piston - tube top
        voidRatio   0.5;
        overfill    1.3;
        protrusion  1e-3;
        piston      piston;
        tube        tube;
        funnelHeight 0.014;
        pistonSpeed 0.05;
        settleSpeed 2e-3;
        settleTime  0.3;
        seed        1;
        sieve       ((0.60e-3 0) (0.71e-3 0.25) (0.77e-3 0.5) (0.85e-3 1));
        pluviation { friction 0; rollingFriction 0; cohesionEnergyDensity 0; }
    }
    \endverbatim

    \table
        Property     | Description                            | Required | Default
        centre       | tube axis point at the tube top [m]   | yes |
        radius       | tube radius [m]                       | yes |
        height       | cavity depth below the tube top [m]   | yes |
        voidRatio    | target void ratio, for the count      | yes |
        overfill     | grains generated / target count       | no  | 1.3
        protrusion   | mean top surface above the tube top [m] | no | 1e-3
        protrusionTolerance | accepted error of it [m]       | no  | 2e-5
        piston       | name of the piston wall               | yes |
        tube         | name of the tube wall                 | no  | tube
        funnelHeight | tube extent above its top [m] (prep.) | no  | 0.014
        pistonSpeed  | [m/s]                                 | no  | 0.05
        settleSpeed  | settled when all grains are slower [m/s] | no | 2e-3
        settleTime   | maximum time of each settling [s]     | no  | 0.3
        seed         | random seed                           | no  | 1
        sieve        | (diameter, mass fraction passing)     | no  | Ottawa 20/30
        pluviation   | contact overrides during (b)          | no  | see above
        interiorSamples | Monte-Carlo points                 | no  | 200000
    \endtable

    The axis of the tube is the normal of the piston.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "Random.H"
#include "Tuple2.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "clockTime.H"
#include "mathematicalConstants.H"
#include "demCloud.H"

using namespace Foam;
using constant::mathematical::pi;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Number-weighted CDF of a mass-based sieve table, tabulated: returns the
//  diameters, cdf the cumulative number fraction at them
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


//- Diameter of the number-CDF value u
scalar sampleDiameter
(
    const scalarList& dTab,
    const scalarList& cdf,
    const scalar u
)
{
    label b = 1;
    while (b < cdf.size() - 1 && cdf[b] < u) ++b;
    const scalar t = (u - cdf[b-1])/max(cdf[b] - cdf[b-1], VSMALL);
    return dTab[b-1] + t*(dTab[b] - dTab[b-1]);
}


//- Set the contact overrides of the pluviation in every material and
//  material pair
void overrideContacts(dictionary& dict, const dictionary& over)
{
    const wordList keys
    ({"friction", "rollingFriction", "cohesionEnergyDensity", "restitution"});
    for (const word& group : wordList({"materials", "materialPairs"}))
    {
        dictionary* gPtr = dict.findDict(group);
        if (!gPtr)
        {
            continue;
        }
        for (const word& m : gPtr->toc())
        {
            dictionary* mPtr = gPtr->findDict(m);
            if (!mPtr)
            {
                continue;
            }
            for (const word& k : keys)
            {
                if (over.found(k))
                {
                    mPtr->set(k, over.get<scalar>(k));
                }
                else if (k != "restitution" && mPtr->found(k))
                {
                    // Default of the pluviation: frictionless, cohesionless
                    mPtr->set(k, scalar(0));
                }
            }
        }
    }
}


//- The measured state of the specimen
struct specimenStats
{
    label n = 0;
    scalar zPiston = 0;
    scalar topMean = 0;
    scalar topMin = 0;
    scalar topMax = 0;
    label nColumns = 0;
    scalar zoneMin = 0;
    scalar zoneMax = 0;
    scalar voidRatio = 0;
    scalar interiorVoidRatio = 0;
    scalar interiorHeight = 0;
    scalar coordination = 0;
    scalar coordinationWalls = 0;
    scalar interiorCoordination = 0;
    label nInterior = 0;
    label nBelowPiston = 0;
    label nOutside = 0;
    scalar maxSpeed = 0;
};


//- Measure the specimen: axial coordinates s relative to the tube top
specimenStats measure
(
    const demCloud& cloud,
    const vector& centre,
    const vector& axis,
    const scalar radius,
    const scalar d50,
    const label pistoni,
    const label nSamples,
    const scalar overlapTol
)
{
    specimenStats st;
    const label n = cloud.size();
    st.n = n;
    st.zPiston = (cloud.walls().point(pistoni) - centre) & axis;
    const UList<vector>& x = cloud.position();
    const UList<scalar>& d = cloud.diameter();

    // Lateral frame
    vector e1(axis ^ vector(1, 0, 0));
    if (mag(e1) < 0.1)
    {
        e1 = axis ^ vector(0, 1, 0);
    }
    e1 /= mag(e1);
    const vector e2(axis ^ e1);

    scalarField s(n), a(n), b(n);
    scalar Vs = 0;
    forAll(x, i)
    {
        const vector r(x[i] - centre);
        s[i] = r & axis;
        a[i] = r & e1;
        b[i] = r & e2;
        Vs += pi*pow3(d[i])/6;
        const scalar R = 0.5*d[i];
        if (s[i] - R < st.zPiston - overlapTol*d[i])
        {
            ++st.nBelowPiston;
        }
        if (Foam::sqrt(sqr(a[i]) + sqr(b[i])) + R > radius + overlapTol*d[i])
        {
            ++st.nOutside;
        }
        st.maxSpeed = max(st.maxSpeed, mag(cloud.velocity()[i]));
    }

    // Top surface: highest grain top per square column of width d50 whose
    // centre is inside radius - d50/2
    const label nc = label(2*radius/d50) + 1;
    const scalar w = 2*radius/nc;
    scalarList colTop(nc*nc, -VGREAT);
    forAll(x, i)
    {
        const label ia = min(nc - 1, max(label(0), label((a[i] + radius)/w)));
        const label ib = min(nc - 1, max(label(0), label((b[i] + radius)/w)));
        colTop[ia*nc + ib] = max(colTop[ia*nc + ib], s[i] + 0.5*d[i]);
    }
    scalar sum = 0;
    st.topMin = VGREAT;
    st.topMax = -VGREAT;
    for (label ia = 0; ia < nc; ++ia)
    for (label ib = 0; ib < nc; ++ib)
    {
        const scalar ca = -radius + (ia + 0.5)*w;
        const scalar cb = -radius + (ib + 0.5)*w;
        const scalar t = colTop[ia*nc + ib];
        if (sqr(ca) + sqr(cb) > sqr(radius - 0.5*d50) || t < -0.5*VGREAT)
        {
            continue;
        }
        sum += t;
        st.topMin = min(st.topMin, t);
        st.topMax = max(st.topMax, t);
        ++st.nColumns;
    }
    st.topMean = sum/max(st.nColumns, label(1));

    // Large-scale flatness: the mean column top of zones of 3 x 3 columns
    // (about 3 D50 square, zones of at least 4 columns)
    {
        const label nz = (nc + 2)/3;
        scalarList zSum(nz*nz, scalar(0));
        labelList zCount(nz*nz, label(0));
        for (label ia = 0; ia < nc; ++ia)
        for (label ib = 0; ib < nc; ++ib)
        {
            const scalar ca = -radius + (ia + 0.5)*w;
            const scalar cb = -radius + (ib + 0.5)*w;
            const scalar t = colTop[ia*nc + ib];
            if (sqr(ca) + sqr(cb) > sqr(radius - 0.5*d50) || t < -0.5*VGREAT)
            {
                continue;
            }
            zSum[(ia/3)*nz + ib/3] += t;
            ++zCount[(ia/3)*nz + ib/3];
        }
        st.zoneMin = VGREAT;
        st.zoneMax = -VGREAT;
        forAll(zSum, k)
        {
            if (zCount[k] >= 4)
            {
                st.zoneMin = min(st.zoneMin, zSum[k]/zCount[k]);
                st.zoneMax = max(st.zoneMax, zSum[k]/zCount[k]);
            }
        }
    }

    const scalar area = pi*sqr(radius);
    st.voidRatio = area*(st.topMean - st.zPiston)/max(Vs, VSMALL) - 1;

    // Interior: farther than d50 from the tube wall, the piston and the top
    const scalar rIn = radius - d50;
    const scalar s0 = st.zPiston + d50;
    const scalar s1 = st.topMean - d50;
    st.interiorHeight = max(s1 - s0, scalar(0));
    if (s1 > s0 && rIn > 0)
    {
        Random rnd(4321);
        label nIn = 0, nTried = 0;
        while (nTried < nSamples)
        {
            const scalar pa = rIn*(2*rnd.sample01<scalar>() - 1);
            const scalar pb = rIn*(2*rnd.sample01<scalar>() - 1);
            if (sqr(pa) + sqr(pb) > sqr(rIn))
            {
                continue;
            }
            const scalar ps = s0 + (s1 - s0)*rnd.sample01<scalar>();
            ++nTried;
            forAll(x, i)
            {
                if
                (
                    sqr(ps - s[i]) + sqr(pa - a[i]) + sqr(pb - b[i])
                  < sqr(0.5*d[i])
                )
                {
                    ++nIn;
                    break;
                }
            }
        }
        const scalar phi = scalar(nIn)/nTried;
        st.interiorVoidRatio = (1 - phi)/max(phi, VSMALL);
    }

    // Coordination numbers
    st.coordination = cloud.coordinationNumber();
    st.coordinationWalls = cloud.coordinationNumber(true);
    labelList z(n, 0);
    for (const demCloud::pairEntry& p : cloud.pairs())
    {
        if (mag(x[p.i] - x[p.j]) < 0.5*(d[p.i] + d[p.j]))
        {
            ++z[p.i];
            ++z[p.j];
        }
    }
    label zSum = 0;
    forAll(x, i)
    {
        if
        (
            Foam::sqrt(sqr(a[i]) + sqr(b[i])) < rIn
         && s[i] > s0 && s[i] < s1
        )
        {
            zSum += z[i];
            ++st.nInterior;
        }
    }
    st.interiorCoordination = scalar(zSum)/max(st.nInterior, label(1));

    return st;
}


void report(const word& stage, const specimenStats& st)
{
    Info<< "efaPrepareSpecimen: " << stage << ": " << st.n << " grains" << nl
        << "    piston at s = " << st.zPiston
        << " m, top surface mean " << st.topMean << " m (columns: min "
        << st.topMin << ", max " << st.topMax << ", " << st.nColumns << "; zones of 3 x 3: "
        << st.zoneMin << " to " << st.zoneMax << ")" << nl
        << "    void ratio (whole specimen) " << st.voidRatio << nl
        << "    void ratio (interior, " << st.interiorHeight
        << " m high) " << st.interiorVoidRatio << nl
        << "    coordination number " << st.coordination
        << " (grain contacts), " << st.coordinationWalls
        << " (with walls), interior " << st.interiorCoordination << " ("
        << st.nInterior << " grains)" << nl
        << "    grains below the piston " << st.nBelowPiston
        << ", outside the tube " << st.nOutside
        << "; maximum speed " << st.maxSpeed << " m/s" << endl;
}


//- Evolve until every grain is slower than vTol (checked every chunk of
//  steps), at most tMax; returns the time taken
scalar settle(demCloud& cloud, const scalar vTol, const scalar tMax)
{
    const label chunk = 500;
    const scalar t0 = cloud.time();
    const label nMax = label(tMax/cloud.deltaT() + 0.5);
    for (label done = 0; done < nMax; done += chunk)
    {
        cloud.evolve(min(chunk, nMax - done));
        scalar vMax = 0;
        label iMax = -1;
        forAll(cloud.velocity(), i)
        {
            if (mag(cloud.velocity()[i]) > vMax)
            {
                vMax = mag(cloud.velocity()[i]);
                iMax = i;
            }
        }
        if ((done/chunk) % 40 == 0 && iMax >= 0)
        {
            Info<< "    t = " << cloud.time() << " s: maximum speed " << vMax
                << " m/s (grain at " << cloud.position()[iMax] << "), "
                << cloud.nContacts() << " contacts" << endl;
        }
        if (vMax < vTol && done > 10*chunk)
        {
            break;
        }
    }
    return cloud.time() - t0;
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
                    runTime.findInstance(polyMesh::meshSubDir, "points"),
                    runTime,
                    IOobject::MUST_READ
                )
            )
        );
    }

    if (args.found("run"))
    {
        demCloud cloud(runTime, meshPtr.get());
        const scalar dt = cloud.deltaT();
        const scalar T = args.get<scalar>("run");
        const label n = label(T/dt + 0.5);
        const label chunk = 1000;
        const label n0 = cloud.size();
        clockTime timer;
        for (label done = 0; done < n; done += chunk)
        {
            cloud.evolve(min(chunk, n - done));
        }
        const scalar wall = timer.elapsedTime();
        Info<< "efaPrepareSpecimen: DEM wall time " << wall << " s for "
            << n0 << " grains x " << n << " steps = "
            << 1e6*wall/max(scalar(n0)*n, scalar(1))
            << " us per particle-step; " << cloud.nContacts()
            << " contacts, " << cloud.nRebuilds() << " list rebuilds"
            << endl;
        runTime.setTime(cloud.time(), runTime.timeIndex() + 1);
        cloud.write();
        Info<< "efaPrepareSpecimen: ran " << n << " DEM steps to t = "
            << cloud.time() << " s; " << cloud.size() << " grains, "
            << cloud.nRemoved() << " removed; written to "
            << runTime.timeName() << nl << "End" << endl;
        return 0;
    }

    const word cloudName("demCloud");
    IOdictionary props
    (
        IOobject
        (
            cloudName + "Properties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const dictionary& prep = props.subDict("preparation");

    const vector centre(prep.get<vector>("centre"));
    const scalar radius = prep.getCheck<scalar>("radius", scalarMinMax::ge(0));
    const scalar height = prep.getCheck<scalar>("height", scalarMinMax::ge(0));
    const scalar e = prep.getCheck<scalar>("voidRatio", scalarMinMax::ge(0));
    const scalar overfill =
        prep.getCheckOrDefault<scalar>("overfill", 1.3, scalarMinMax::ge(1));
    const scalar protrusion =
        prep.lookupOrDefault<scalar>("protrusion", 1e-3);
    const scalar protrusionTol =
        prep.getCheckOrDefault<scalar>
        (
            "protrusionTolerance", 2e-5, scalarMinMax::ge(SMALL)
        );
    const word pistonName(prep.get<word>("piston"));
    const word tubeName(prep.lookupOrDefault<word>("tube", "tube"));
    const scalar funnelHeight =
        prep.lookupOrDefault<scalar>("funnelHeight", 0.014);
    const scalar pistonSpeed =
        prep.getCheckOrDefault<scalar>
        (
            "pistonSpeed", 0.05, scalarMinMax::ge(SMALL)
        );
    const scalar settleSpeed =
        prep.getCheckOrDefault<scalar>
        (
            "settleSpeed", 2e-3, scalarMinMax::ge(SMALL)
        );
    const scalar settleTime =
        prep.getCheckOrDefault<scalar>
        (
            "settleTime", 0.3, scalarMinMax::ge(SMALL)
        );
    const label nSamples =
        prep.lookupOrDefault<label>("interiorSamples", 200000);
    const scalar rho = props.lookupOrDefault<scalar>("density", 2650);
    const scalar overlapTol =
        props.lookupOrDefault<scalar>("overlapTolerance", 0.01);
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
    if (sieve.size() < 2)
    {
        FatalIOErrorInFunction(prep)
            << "Entry 'sieve': at least two (diameter passing) rows needed"
            << exit(FatalIOError);
    }
    for (label k = 1; k < sieve.size(); ++k)
    {
        if
        (
            sieve[k].first() <= sieve[k-1].first()
         || sieve[k].second() < sieve[k-1].second()
        )
        {
            FatalIOErrorInFunction(prep)
                << "Entry 'sieve': diameters must increase and the passing "
                << "fractions must not decrease (row " << k << ")"
                << exit(FatalIOError);
        }
    }
    Random rnd(prep.lookupOrDefault<label>("seed", 1));

    // The walls named in 'preparation'
    if (!props.found("walls") || !props.subDict("walls").found(pistonName))
    {
        FatalIOErrorInFunction(prep)
            << "Entry 'piston': no wall '" << pistonName << "' in 'walls'"
            << exit(FatalIOError);
    }
    if (!props.subDict("walls").found(tubeName))
    {
        FatalIOErrorInFunction(prep)
            << "Entry 'tube': no wall '" << tubeName << "' in 'walls'"
            << exit(FatalIOError);
    }

    // The dictionary of the preparation: no removal, no initial table,
    // the piston 'height' below the tube top, the tube extended upwards
    dictionary finalDict(props);
    finalDict.remove("removal");
    finalDict.remove("initialParticles");
    finalDict.remove("preparation");
    dictionary& pistonDict =
        finalDict.subDict("walls").subDict(pistonName);
    vector axis(pistonDict.get<vector>("normal"));
    axis /= mag(axis);
    pistonDict.set("point", centre - height*axis);
    pistonDict.set("speed", scalar(0));
    pistonDict.remove("travel");
    finalDict.subDict("walls").subDict(tubeName).set("sMax", funnelHeight);

    dictionary pluvDict(finalDict);
    overrideContacts(pluvDict, prep.subOrEmptyDict("pluviation"));

    // A cloud written earlier at the start time is replaced
    for (const word& dir : wordList({"lagrangian", "uniform"}))
    {
        const fileName old(runTime.timePath()/dir/cloudName);
        if (isDir(old))
        {
            Info<< "efaPrepareSpecimen: replacing " << old << endl;
            rmDir(old);
        }
    }

    // (a) sizes and count
    scalarList cdf;
    const scalarList dTab(numberCdfDiameters(sieve, cdf));
    scalar meanV = 0;
    scalar d50 = 0;
    {
        // Mean grain volume of the number distribution (quadrature)
        const label nq = 20000;
        for (label k = 0; k < nq; ++k)
        {
            meanV += pi*pow3(sampleDiameter(dTab, cdf, (k + 0.5)/nq))/6;
        }
        meanV /= nq;
        // Mass median
        scalar m = 0, mTot = 0;
        scalarList dq(nq);
        for (label k = 0; k < nq; ++k)
        {
            dq[k] = sampleDiameter(dTab, cdf, (k + 0.5)/nq);
            mTot += pow3(dq[k]);
        }
        for (label k = 0; k < nq && m < 0.5*mTot; ++k)
        {
            m += pow3(dq[k]);
            d50 = dq[k];
        }
    }
    const scalar area = pi*sqr(radius);
    const label nTarget = label(area*height/((1 + e)*meanV) + 0.5);
    const label N = label(overfill*nTarget + 0.5);
    const scalar dMax = sieve.last().first();
    Info<< "efaPrepareSpecimen: tube radius " << radius << " m, cavity "
        << height << " m, target void ratio " << e << ", mean grain volume "
        << meanV << " m^3, D50 " << d50 << " m -> " << nTarget
        << " grains at the target; generating " << N << endl;

    autoPtr<demCloud> pluvPtr
    (
        new demCloud(runTime, meshPtr.get(), pluvDict, cloudName + "Pluviation")
    );
    demCloud& pluv = pluvPtr();
    const label pistoni = pluv.walls().findWall(pistonName);

    // Jittered square lattice in the funnel, from just above the tube top
    vector e1(axis ^ vector(1, 0, 0));
    if (mag(e1) < 0.1)
    {
        e1 = axis ^ vector(0, 1, 0);
    }
    e1 /= mag(e1);
    const vector e2(axis ^ e1);
    const scalar a = 1.1*dMax;
    const scalar rIn = radius - 0.55*dMax;
    DynamicList<vector> sites;
    const label nLattice = label(rIn/a) + 1;
    for (label layer = 0; sites.size() < N; ++layer)
    {
        const label before = sites.size();
        for (label i = -nLattice; i <= nLattice; ++i)
        for (label j = -nLattice; j <= nLattice; ++j)
        {
            const vector p(i*a*e1 + j*a*e2);
            if (mag(p) <= rIn && sites.size() < N)
            {
                sites.append(centre + p + (0.5*a + layer*a)*axis);
            }
        }
        if (sites.size() == before)
        {
            FatalIOErrorInFunction(prep)
                << "Entry 'radius' " << radius << " m holds no grain of "
                << dMax << " m" << exit(FatalIOError);
        }
    }
    const scalar latticeTop = (sites.last() - centre) & axis;
    if (latticeTop + dMax > funnelHeight)
    {
        FatalIOErrorInFunction(prep)
            << "Entry 'funnelHeight' " << funnelHeight << " m: the " << N
            << " grains need a funnel of at least " << latticeTop + dMax
            << " m (or a smaller 'overfill')" << exit(FatalIOError);
    }
    for (const vector& site : sites)
    {
        const scalar jitter = 0.04*dMax;
        const vector dx
        (
            jitter*(2*rnd.sample01<scalar>() - 1)*e1
          + jitter*(2*rnd.sample01<scalar>() - 1)*e2
        );
        pluv.addParticle
        (
            site + dx,
            sampleDiameter(dTab, cdf, rnd.sample01<scalar>()),
            rho
        );
    }
    pluv.checkTimeStep();

    // (b) pluviation and packing
    const scalar tPluv = settle(pluv, settleSpeed, settleTime);
    Info<< "efaPrepareSpecimen: pluviation settled in " << tPluv << " s ("
        << pluv.nContacts() << " contacts)" << endl;
    report
    (
        "pluviated pack",
        measure
        (
            pluv, centre, axis, radius, d50, pistoni, nSamples, overlapTol
        )
    );

    auto measureCloud = [&](const demCloud& c)
    {
        return measure
        (
            c, centre, axis, radius, d50, pistoni, nSamples, overlapTol
        );
    };

    // Raise the piston until the mean top surface is at 'protrusion',
    // approached from below (the piston only moves up); each raise but the
    // last covers 90 % of the gap, as the pack dilates a little when it is
    // pushed along the tube wall
    auto raise = [&](demCloud& c, specimenStats st)
    {
        for (label iter = 0; iter < 6; ++iter)
        {
            const scalar gap = protrusion - st.topMean;
            if (mag(gap) < protrusionTol)
            {
                break;
            }
            if (gap < 0)
            {
                WarningInFunction
                    << "The top surface is " << -gap << " m above the "
                    << "protrusion; the piston does not move down" << endl;
                break;
            }
            const scalar lift = (gap > 5*protrusionTol ? 0.9*gap : gap);
            c.walls().setMotion(pistoni, pistonSpeed, lift);
            while (c.walls().remaining(pistoni) > 0)
            {
                c.evolve(500);
            }
            const scalar t = settle(c, settleSpeed, settleTime);
            st = measureCloud(c);
            Info<< "efaPrepareSpecimen: piston raised by " << lift
                << " m, settled in " << t << " s: top surface "
                << st.topMean << " m" << endl;
        }
        return st;
    };

    // (c) strike off: remove the grains whose centre is outside the tube
    {
        List<bool> out(pluv.size(), false);
        label nOut = 0;
        forAll(pluv.position(), i)
        {
            const vector r(pluv.position()[i] - centre);
            const scalar s = r & axis;
            if (s > 0 || mag(r - s*axis) > radius)
            {
                out[i] = true;
                ++nOut;
            }
        }
        pluv.removeFlagged(out);
        Info<< "efaPrepareSpecimen: removed " << nOut << " grains outside "
            << "the tube; " << pluv.size() << " remain" << endl;
    }
    if (pluv.size() < 0.98*nTarget/overfill)
    {
        WarningInFunction
            << "Only " << pluv.size() << " grains in the cavity: the pack "
            << "did not fill it; increase 'overfill'" << endl;
    }
    settle(pluv, settleSpeed, settleTime);
    specimenStats st(measureCloud(pluv));
    report("struck-off specimen", st);

    // (d) raise with the pluviation contacts (no shear dilation along the
    // tube wall), then switch the full contact law on and re-settle
    st = raise(pluv, st);

    demCloud cloud(runTime, meshPtr.get(), finalDict, cloudName);
    forAll(pluv.position(), i)
    {
        cloud.addParticle
        (
            pluv.position()[i], pluv.diameter()[i], pluv.density()[i]
        );
    }
    cloud.walls().setState
    (
        pistoni, pluv.walls().point(pistoni), 0, 0,
        pluv.walls().travelled(pistoni)
    );
    pluvPtr.clear();
    cloud.checkTimeStep();
    const scalar tSettle = settle(cloud, settleSpeed, settleTime);
    Info<< "efaPrepareSpecimen: re-settled with the full contact law in "
        << tSettle << " s" << endl;
    st = raise(cloud, measureCloud(cloud));

    // MICP treatment of the raised specimen (cohesionModel cementedBond):
    // the pairs touching now get their bonds, which pull the grains to
    // their cemented equilibrium; let that settle before the test
    const label nCemented = cloud.cement();
    if (nCemented)
    {
        const scalar tBond = settle(cloud, settleSpeed, settleTime);
        Info<< "efaPrepareSpecimen: cemented " << nCemented
            << " contacts, settled in " << tBond << " s" << endl;
        st = measureCloud(cloud);
    }

    report("specimen", st);
    Info<< "    protrusion " << st.topMean << " m (target " << protrusion
        << "), highest grain top " << st.topMax << " m, target void ratio "
        << e << nl
        << "    kinetic energy " << cloud.kineticEnergy() << " J" << endl;

    // Machine-readable summary
    {
        const fileName dir(runTime.globalPath()/"postProcessing"/"efaPrepareSpecimen");
        mkDir(dir);
        OFstream os(dir/"specimen.dat");
        os.precision(8);
        os  << "grains " << st.n << nl
            << "targetVoidRatio " << e << nl
            << "voidRatio " << st.voidRatio << nl
            << "interiorVoidRatio " << st.interiorVoidRatio << nl
            << "interiorHeight " << st.interiorHeight << nl
            << "coordinationNumber " << st.coordination << nl
            << "coordinationNumberWithWalls " << st.coordinationWalls << nl
            << "interiorCoordinationNumber " << st.interiorCoordination << nl
            << "pistonPosition " << st.zPiston << nl
            << "topMean " << st.topMean << nl
            << "topMin " << st.topMin << nl
            << "topMax " << st.topMax << nl
            << "zoneTopMin " << st.zoneMin << nl
            << "zoneTopMax " << st.zoneMax << nl
            << "d50 " << d50 << nl
            << "belowPiston " << st.nBelowPiston << nl
            << "outsideTube " << st.nOutside << nl
            << "maxSpeed " << st.maxSpeed << nl
            << "cementedContacts " << nCemented << nl;
    }

    cloud.setTime(runTime.value());
    cloud.write(runTime.timeName());
    Info<< "efaPrepareSpecimen: written to " << runTime.timeName()
        << "/lagrangian/" << cloudName << nl << "End" << endl;

    return 0;
}


// ************************************************************************* //
