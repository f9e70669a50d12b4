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
    demCloud's constructor (its settings), evolve and the edits of the
    cloud. (About 550 lines: what is left once the storage, neighbour
    list, integrator, removal and time-step check are their own classes;
    evolve is one DEM step loop, kept whole.)

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "verletIntegrator.H"
#include "Time.H"
#include "polyMesh.H"
#include "mathematicalConstants.H"
#include "contactGeometry.H"
#include "IFstream.H"
#include "Switch.H"
#include <algorithm>
#include <vector>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}


// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

Foam::IOobject propertiesIO
(
    const Foam::Time& runTime,
    const Foam::word& cloudName,
    const Foam::IOobject::readOption r
)
{
    return Foam::IOobject
    (
        cloudName + "Properties",
        runTime.constant(),
        runTime,
        r,
        Foam::IOobject::NO_WRITE,
        false
    );
}


} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

// Entry KEY of DICT (DEFLT if absent), stopped with a FatalIOError naming
// the entry, its value, the range and the file unless it is >= MINVAL
// (> MINVAL if STRICT)
Foam::scalar Foam::demCloud::checkedEntry
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar minVal,
    const bool strict,
    const char* what
)
{
    const Foam::scalar value = dict.getOrDefault<Foam::scalar>(key, deflt);
    if (strict ? !(value > minVal) : !(value >= minVal))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' " << value << " in " << dict.name()
            << ": " << what << " must be " << (strict ? "> " : ">= ")
            << minVal << Foam::nl
            << Foam::exit(Foam::FatalIOError);
    }
    return value;
}


void Foam::demCloud::append
(
    const label id,
    const label origId,
    const vector& x,
    const scalar d,
    const scalar rho
)
{
    appendGrain(id, origId, x, d, rho, particleMaterial_);
    nextId_ = max(nextId_, id + 1);
    neighbours_.invalidate();
    forcesValid_ = false;
}


void Foam::demCloud::resizeCoupling()
{
    const label n = size();
    if (fluidVelocity_.size() != n)
    {
        fluidVelocity_.setSize(n, Zero);
    }
    if (fluidDragCoeff_.size() != n)
    {
        fluidDragCoeff_.setSize(n, 0);
    }
    if (fluidForce_.size() != n)
    {
        fluidForce_.setSize(n, Zero);
    }
    fluidImpulse_.setSize(n);
    fluidImpulse_ = Zero;
}


void Foam::demCloud::checkTimeStep() const
{
    timeStep_.check(name_, dict_, law_, *this, pairs_, deltaT_);
}


void Foam::demCloud::buildLists()
{
    if (decomp_.valid())
    {
        // Migration, halo and lists (collective)
        redistribute(false);
        return;
    }
    pairConstValid_ = false;
    neighbours_.build
    (
        x_,
        d_,
        frozen_,
        motion_.valid() ? motion_->indices(origId_, false) : labelList(),
        walls_,
        skin_
    );
}


bool Foam::demCloud::needRebuild() const
{
    if (decomp_.valid())
    {
        // The processors build together (one bool reduce per step)
        return returnReduce
        (
            neighbours_.needRebuild(x_, walls_, skin_),
            orOp<bool>()
        );
    }
    return neighbours_.needRebuild(x_, walls_, skin_);
}


void Foam::demCloud::compact(const UList<bool>& keep)
{
    const label n = size();
    const labelList oldToNew(compactGrains(keep));
    const label k = size();
    if (k == n)
    {
        return;
    }
    if (decomp_.valid())
    {
        label nKept = 0;
        for (label i = 0; i < nOwned_; ++i)
        {
            if (keep[i])
            {
                ++nKept;
            }
        }
        decomp_->compact(oldToNew, nOwned_);
        nOwned_ = nKept;
    }

    // The coupling arrays (if sized by the storage)
    auto compactField = [&](auto& fld)
    {
        if (fld.size() == n)
        {
            forAll(oldToNew, i)
            {
                if (oldToNew[i] >= 0)
                {
                    fld[oldToNew[i]] = fld[i];
                }
            }
            fld.setSize(k);
        }
    };
    compactField(fluidVelocity_);
    compactField(fluidDragCoeff_);
    compactField(fluidForce_);

    neighbours_.compact(oldToNew, k);
    pairConstValid_ = false;
}


void Foam::demCloud::removeParticles()
{
    if (!removal_.active())
    {
        return;
    }
    boolList keep;
    scalar mass = 0;
    label count = removal_.select(x_, mass_, keep, mass);
    if (decomp_.valid())
    {
        // The ghosts go with their owner (the same criterion on the same
        // position); the owned ones are counted, over the processors
        count = 0;
        mass = 0;
        for (label i = 0; i < nOwned_; ++i)
        {
            if (!keep[i])
            {
                ++count;
                mass += mass_[i];
            }
        }
        reduce(count, sumOp<label>());
        if (count == 0)
        {
            return;
        }
        reduce(mass, sumOp<scalar>());
        compact(keep);
        removal_.record
        (
            time_, name_, demTime_, count, mass,
            returnReduce(nOwned_, sumOp<label>())
        );
        return;
    }
    if (count == 0)
    {
        return;
    }
    compact(keep);
    removal_.record(time_, name_, demTime_, count, mass, size());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCloud::demCloud
(
    const Time& runTime,
    const polyMesh* meshPtr,
    const word& cloudName
)
:
    demCloud
    (
        runTime,
        meshPtr,
        IOdictionary(propertiesIO(runTime, cloudName, IOobject::MUST_READ)),
        cloudName
    )
{}


Foam::demCloud::demCloud
(
    const Time& runTime,
    const polyMesh* meshPtr,
    const dictionary& dict,
    const word& cloudName
)
:
    regIOobject
    (
        IOobject
        (
            cloudName,
            runTime.timeName(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    time_(runTime),
    meshPtr_(meshPtr),
    name_(cloudName),
    dict_(propertiesIO(runTime, cloudName, IOobject::NO_READ), dict),
    law_(dict_),
    deltaT_(dict_.getCheck<scalar>("timeStep", scalarMinMax::ge(VSMALL))),
    g_(dict_.getOrDefault<vector>("gravity", vector(0, 0, -9.81))),
    // skin: >= 0 if given (0: the lists are rebuilt at every step); -1
    // marks it absent, replaced by 0.1 d_min once the grains are read
    skin_
    (
        dict_.found("skin")
      ? checkedEntry(dict_, "skin", 0, 0, false, "the Verlet skin [m]")
      : -1
    ),
    timeStep_
    (
        checkedEntry
        (
            dict_, "characteristicVelocity", 1, 0, true,
            "the impact velocity of the Hertz time [m/s]"
        )
    ),
    particleMaterial_
    (
        law_.materials().index
        (
            dict_.getOrDefault<word>("particleMaterial", "sand")
        )
    ),
    walls_
    (
        dict_.found("walls") ? dict_.subDict("walls") : dictionary::null,
        law_.materials(),
        meshPtr
    ),
    demTime_(runTime.value()),
    stepIndex_(0),
    frozenAll_(false),
    nextId_(0),
    neighbours_(),
    pairs_(neighbours_.pairs()),
    wallPairs_(neighbours_.wallPairs()),
    forcesValid_(false),
    pairConst_(),
    wallConst_(),
    pairConstValid_(false),
    contactBlocks_(dict_.getOrDefault<bool>("contactBlocks", true)),
    contactSimd_(readContactSimd(dict_)),
    removal_(dict_),
    initialCount_(0),
    nContacts_(0),
    nWallContacts_(0),
    nBrokenBonds_(0),
    motion_()
{
    if (dict_.found("prescribedMotion"))
    {
        motion_.reset
        (
            new prescribedMotion(dict_.subDict("prescribedMotion"))
        );
    }

    readDecompositionSwitch();
    readGrainOrder();

    if (!readCloud(runTime.timeName()))
    {
        fileName file;
        if (dict_.readIfPresent("initialParticles", file))
        {
            file.expand();
            if (!file.isAbsolute())
            {
                // the case, not processorN/: every processor reads the
                // same table (the cloud is replicated)
                file = runTime.globalPath()/file;
            }
            readInitialParticles(file);
        }
        initialCount_ = size();
    }

    if (skin_ < 0)
    {
        scalar dMin = VGREAT;
        forAll(d_, i)
        {
            dMin = min(dMin, d_[i]);
        }
        skin_ = (size() ? 0.1*dMin : 1e-4);
    }

    if (size() && stepIndex_ == 0 && !forcesValid_)
    {
        checkOverlaps();
    }

    if (size())
    {
        checkTimeStep();
    }

    Info<< "demCloud " << name_ << ": " << size() << " grains, "
        << walls_.size() << " wall elements (" << walls_.names().size()
        << " walls), DEM step " << deltaT_ << " s, skin " << skin_ << " m"
        << ", contactBlocks " << Switch(contactBlocks_) << " (contactSimd "
        << (contactSimd_ == simdType::avx2 ? "avx2, 4" : "sse2, 2")
        << " contacts at a time)" << endl;

    // Before the decomposition: every processor holds every grain
    orderGrains();

    if (decomposedMode_)
    {
        setupDecomposition();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demCloud::addParticle
(
    const vector& x,
    const scalar d,
    const scalar rho
)
{
    if (decomp_.valid())
    {
        FatalErrorInFunction
            << "demCloud " << name_ << ": grains cannot be added to a"
            << " decomposed cloud (decomposition decomposed)"
            << exit(FatalError);
    }
    const label id = nextId_;
    append(id, id, x, d, rho);
    ++initialCount_;
    // (appended after the grains in spatial order)
    ordered_ = false;
    return size() - 1;
}


void Foam::demCloud::setFrozen(const label i, const bool f)
{
    frozen_[i] = f;
    if (f)
    {
        v_[i] = Zero;
        omega_[i] = Zero;
    }
    neighbours_.invalidate();
}


void Foam::demCloud::removeFlagged(const UList<bool>& flag)
{
    if (decomp_.valid())
    {
        FatalErrorInFunction
            << "demCloud " << name_ << ": grains cannot be removed by flag"
            << " from a decomposed cloud (decomposition decomposed)"
            << exit(FatalError);
    }
    List<bool> keep(size());
    forAll(keep, i)
    {
        keep[i] = !flag[i];
    }
    const label n0 = size();
    compact(keep);
    initialCount_ -= n0 - size();
    neighbours_.invalidate();
    forcesValid_ = false;
}


Foam::label Foam::demCloud::cement()
{
    const cohesionModel& model = law_.cohesion();
    if (!model.bonds())
    {
        return 0;
    }
    if (!neighbours_.valid())
    {
        buildLists();
    }
    label nBonds = 0;
    for (pairEntry& p : pairs_)
    {
        const label i = p.i;
        const label j = p.j;
        const contactGeometry g
        (
            contactGeometry::particleParticle
            (
                x_[i], x_[j], 0.5*d_[i], 0.5*d_[j], v_[i], v_[j],
                omega_[i], omega_[j], mass_[i], mass_[j]
            )
        );
        contactHistory h(neighbours_.history(p));
        if
        (
            model.cement
            (
                law_.materials().pair(material_[i], material_[j]),
                g, id_[i], id_[j], h
            )
        )
        {
            ++nBonds;
        }
        neighbours_.setHistory(p, h);
    }
    Info<< "demCloud " << name_ << ": cemented " << nBonds << " contacts"
        << endl;

    // The bonds stiffen the grains: check the step again
    if (nBonds > 0 && size())
    {
        checkTimeStep();
    }
    return nBonds;
}


Foam::labelList Foam::demCloud::applyPrescribedMotion()
{
    if (!motion_.valid())
    {
        return labelList();
    }
    const labelList idx(motion_->indices(origId_, stepIndex_ == 0));
    for (const label i : idx)
    {
        if (!frozen_[i])
        {
            frozen_[i] = true;
            neighbours_.invalidate();
        }
        v_[i] = motion_->velocity();
        omega_[i] = motion_->angularVelocity();
    }
    return idx;
}


void Foam::demCloud::evolve(const label nSubSteps)
{
    removeParticles();
    resizeCoupling();

    if
    (
        frozenAll_
     || (
            decomp_.valid()
          ? returnReduce(nOwned_, sumOp<label>()) == 0
          : size() == 0
        )
    )
    {
        demTime_ += nSubSteps*deltaT_;
        stepIndex_ += nSubSteps;
        return;
    }

    if (!timeStep_.checked())
    {
        checkTimeStep();
    }

    // Prescribed-motion grains: velocities set, not integrated
    const labelList moved(applyPrescribedMotion());
    const label nBroken0 = nBrokenBonds_;

    if (needRebuild())
    {
        buildLists();
    }
    if (!forcesValid_)
    {
        // Forces of the initial state; the springs are not advanced
        computeForces(0);
        forcesValid_ = true;
    }

    const scalar dt = deltaT_;

    // No fluid (DEM only, or grains outside the mesh only): the half kick
    // without the drag terms (verletIntegrator: the same numbers)
    bool fluid = false;
    forAll(fluidDragCoeff_, i)
    {
        if (fluidDragCoeff_[i] != 0 || fluidForce_[i] != vector::zero)
        {
            fluid = true;
            break;
        }
    }
    const UList<scalar> noK;
    const UList<scalar>& K = fluid ? fluidDragCoeff_ : noK;

    // The prescribed-motion table's folder, once per call, not per sub-step
    const fileName motionDir
    (
        moved.size()
      ? time_.globalPath()/"postProcessing"/(name_ + "PrescribedMotion")
       /time_.timeName()
      : fileName()
    );

    for (label step = 0; step < nSubSteps; ++step)
    {
        // First half kick (implicit in the drag) and drift
        verletIntegrator::halfKick
        (
            *this, dt, fluidVelocity_, K, fluidForce_, fluidImpulse_, true,
            nOwned(), contactSimd_ == simdType::avx2
        );
        verletIntegrator::drift(*this, dt, moved);

        walls_.move(dt);

        if (decomp_.valid())
        {
            // One exchange with the neighbours: the rebuild flags and the
            // ghosts
            if
            (
                decomp_->refresh
                (
                    nOwned_, x_, v_, omega_,
                    neighbours_.needRebuild(x_, walls_, skin_)
                )
            )
            {
                buildLists();
            }
        }
        else if (needRebuild())
        {
            buildLists();
        }

        computeForces(dt);

        if (moved.size())
        {
            // The reaction on the prescribed grains: contacts only
            vector F(Zero), T(Zero);
            for (const label i : moved)
            {
                F += f_[i] - mass_[i]*g_;
                T += torque_[i];
            }
            motion_->setReaction(F, T);
            motion_->write
            (
                motionDir,
                stepIndex_ + 1,
                demTime_ + dt,
                x_[moved[0]]
            );
        }

        // Second half kick
        verletIntegrator::halfKick
        (
            *this, dt, fluidVelocity_, K, fluidForce_, fluidImpulse_, false,
            nOwned(), contactSimd_ == simdType::avx2
        );

        demTime_ += dt;
        ++stepIndex_;
    }

    if (decomp_.valid())
    {
        // The counters over the processors (three scalar reduces per call)
        nContactsGlobal_ = returnReduce(nContacts_, sumOp<label>());
        nWallContactsGlobal_ = returnReduce(nWallContacts_, sumOp<label>());
        const label nBrokenNow =
            returnReduce(nBrokenBonds_ - nBroken0, sumOp<label>());
        if (nBrokenNow > 0)
        {
            nBrokenBondsGlobal_ += nBrokenNow;
            Info<< "demCloud " << name_ << ": " << nBrokenNow
                << " bonds broken by t = " << demTime_ << " s; broken since"
                << " the start " << nBrokenBondsGlobal_ << ", intact "
                << returnReduce(nBonds(), sumOp<label>()) << endl;
        }
        return;
    }

    if (nBrokenBonds_ > nBroken0)
    {
        Info<< "demCloud " << name_ << ": " << nBrokenBonds_ - nBroken0
            << " bonds broken by t = " << demTime_ << " s; broken since the "
            << "start " << nBrokenBonds_ << ", intact " << nBonds() << endl;
    }
}



// ************************************************************************* //
