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
    The restart data of the cohesion model's per-contact state beyond the
    contact history files (cohesionModel::contactStateName(), e.g.
    parallelBond: the incremental bond forces and moments of the intact
    bonds, in <time>/uniform/<name>/parallelBondState), keyed by the pair
    of grain ids; the model writes and reads its own entries
    (writeContactState, readContactState). The bond state and strength
    are in the contact history files of demCloudIO.C. Written with 17
    digits, so that a restart reproduces an uninterrupted run bitwise.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "Time.H"
#include "IFstream.H"
#include "OSspecific.H"
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::writeBondState(const word& instance) const
{
    const cohesionModel& model = law_.cohesion();
    const word stateName(model.contactStateName());
    if (stateName.empty())
    {
        return;
    }

    DynamicList<label> ids;
    DynamicList<contactHistory> full;
    for (const pairEntry& p : pairs_)
    {
        const contactHistory h(neighbours_.history(p));
        if (model.hasContactState(h))
        {
            ids.append(id_[p.i]);
            ids.append(id_[p.j]);
            full.append(h);
        }
    }
    DynamicList<const contactHistory*> hist(full.size());
    for (const contactHistory& h : full)
    {
        hist.append(&h);
    }

    const IOobject io
    (
        stateName,
        instance,
        "uniform"/name_,
        time_,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
    mkDir(io.path());
    OFstream os(io.objectPath());
    os.precision(17);
    io.writeHeader(os, dictionary::typeName);
    os.writeEntry("pairs", ids);
    model.writeContactState(hist, os);
    IOobject::writeEndDivider(os);
}


void Foam::demCloud::readBondState(const word& instance)
{
    const cohesionModel& model = law_.cohesion();
    const word stateName(model.contactStateName());
    if (stateName.empty())
    {
        return;
    }

    const IOobject io
    (
        stateName,
        instance,
        "uniform"/name_,
        time_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    IFstream is(io.objectPath());
    if (!is.good())
    {
        // Written by another cohesion model: the model's per-contact state
        // starts from its initial value (intact parallel bonds: stress-free)
        Info<< "demCloud " << name_ << ": no " << io.objectPath()
            << ": the " << stateName << " of the contacts starts from its "
            << "initial value (" << model.type() << ")" << endl;
        return;
    }
    const dictionary dict(is);
    const labelList ids(dict.get<labelList>("pairs"));
    if (ids.size() % 2)
    {
        FatalIOErrorInFunction(dict)
            << "Inconsistent list sizes in " << io.objectPath()
            << exit(FatalIOError);
    }
    const label n = ids.size()/2;

    // ids increase along the storage, pairs are sorted by (i, j)
    auto indexOf = [&](const label id) -> label
    {
        const auto it = std::lower_bound(id_.begin(), id_.end(), id);
        return (it != id_.end() && *it == id) ? label(it - id_.begin()) : -1;
    };
    // The whole histories of the listed pairs, read into, stored back
    List<contactHistory*> hist(n, nullptr);
    List<contactHistory> full(n);
    labelList pairOf(n, -1);
    for (label s = 0; s < n; ++s)
    {
        pairEntry key;
        key.i = indexOf(ids[2*s]);
        key.j = indexOf(ids[2*s + 1]);
        const auto it = std::lower_bound
        (
            pairs_.begin(), pairs_.end(), key,
            [](const pairEntry& a, const pairEntry& b)
            {
                return a.i < b.i || (a.i == b.i && a.j < b.j);
            }
        );
        if (it != pairs_.end() && it->i == key.i && it->j == key.j)
        {
            pairOf[s] = label(it - pairs_.begin());
            full[s] = neighbours_.history(*it);
            hist[s] = &full[s];
        }
    }
    const label nSet = model.readContactState(dict, hist);
    for (label s = 0; s < n; ++s)
    {
        if (pairOf[s] >= 0)
        {
            neighbours_.setHistory(pairs_[pairOf[s]], full[s]);
        }
    }
    Info<< "demCloud " << name_ << ": read the " << stateName << " of "
        << nSet << " of " << n << " contacts" << endl;
}


// ************************************************************************* //
