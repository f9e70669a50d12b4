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

#include "wallShearFluctuation.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "MinMax.H"
#include "IOdictionary.H"
#include "Time.H"
#include "stringList.H"

#include <cmath>
#include <cstdint>
#include <vector>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(wallShearFluctuation, 0);
    addToRunTimeSelectionTable
    (
        nearBedForcingModel,
        wallShearFluctuation,
        dictionary
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::wallShearFluctuation::normal()
{
    // Two uniform variates of 53 bits: u1 in (0, 1], u2 in [0, 1)
    const double unit = std::ldexp(1.0, -53);
    const double u1 = (double(engine_() >> 11) + 1)*unit;
    const double u2 = double(engine_() >> 11)*unit;

    // Box-Muller, the cosine branch
    return
        std::sqrt(-2*std::log(u1))
       *std::cos(constant::mathematical::twoPi*u2);
}


void Foam::wallShearFluctuation::reset(const scalar deltaT)
{
    std::vector<std::int64_t> key{std::int64_t(seed_)};
    std::seed_seq seq(key.begin(), key.end());
    engine_.seed(seq);

    deltaT_ = deltaT;
    index_ = 0;
    // the stationary distribution at the start
    r_ = sigma_*normal();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallShearFluctuation::wallShearFluctuation
(
    const dictionary& dict,
    const scalar nu
)
:
    nearBedForcingModel(dict, nu),
    bounds_(dict.subDict(typeName + "Coeffs").get<boundBox>("bounds")),
    sigma_
    (
        dict.subDict(typeName + "Coeffs")
       .getCheckOrDefault<scalar>("relativeRms", 0.4, scalarMinMax(0, 2))
    ),
    timeScale_(0),
    seed_(dict.subDict(typeName + "Coeffs").getOrDefault<label>("seed", 0)),
    engine_(),
    index_(-1),
    deltaT_(0),
    r_(0),
    nDrawn_(0),
    runTimePtr_(nullptr),
    statePtr_()
{
    const dictionary& coeffs = dict.subDict(typeName + "Coeffs");

    if (bounds_.empty())
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'bounds' " << bounds_ << " of " << coeffs.name()
            << " is an empty box: no grain would be forced" << nl
            << exit(FatalIOError);
    }

    scalar timeScalePlus = 0;
    scalar uTau = 0;
    if (coeffs.found("timeScale"))
    {
        timeScale_ =
            coeffs.getCheck<scalar>
            (
                "timeScale", scalarMinMax(VSMALL, GREAT)
            );
    }
    else
    {
        // T+ = T u_tau^2/nu: of the order of the burst period, 100 (Kim,
        // Kline & Reynolds 1971; see the header)
        timeScalePlus =
            coeffs.getCheckOrDefault<scalar>
            (
                "timeScalePlus", 100, scalarMinMax(VSMALL, GREAT)
            );
        if (!coeffs.found("frictionVelocity"))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'frictionVelocity' (u_tau [m/s]) or 'timeScale' ([s])"
                << " is needed in " << coeffs.name()
                << ": the time scale is timeScalePlus nu/u_tau^2" << nl
                << exit(FatalIOError);
        }
        uTau =
            coeffs.getCheck<scalar>
            (
                "frictionVelocity", scalarMinMax(VSMALL, GREAT)
            );
        timeScale_ = timeScalePlus*nu/sqr(uTau);
    }

    Info<< typeName << ": the drag of the grains in " << bounds_
        << " times max(0, 1 + r), r an Ornstein-Uhlenbeck process of rms"
        << " relativeRms " << sigma_ << " and integral time scale "
        << timeScale_ << " s";
    if (uTau > 0)
    {
        Info<< " (timeScalePlus " << timeScalePlus << " nu/u_tau^2, nu "
            << nu << " m2/s, frictionVelocity " << uTau << " m/s)";
    }
    else
    {
        Info<< " (timeScale)";
    }
    Info<< ", seed " << seed_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::wallShearFluctuation::exposed(const point& x) const
{
    return bounds_.contains(x);
}


Foam::scalar Foam::wallShearFluctuation::fluctuation
(
    const label timeIndex,
    const scalar deltaT
)
{
    if (timeIndex < 0 || !(deltaT > 0))
    {
        FatalErrorInFunction
            << "time index " << timeIndex << ", step " << deltaT << " s"
            << exit(FatalError);
    }

    // A sequence from the seed: at the first call, for an earlier index
    // (never in a run) or another step
    if (index_ < 0 || timeIndex < index_ || deltaT != deltaT_)
    {
        reset(deltaT);
    }

    const scalar a = std::exp(-deltaT_/timeScale_);
    const scalar b = sigma_*std::sqrt(1 - a*a);
    while (index_ < timeIndex)
    {
        r_ = a*r_ + b*normal();
        ++index_;
        ++nDrawn_;
    }
    return r_;
}


Foam::scalar Foam::wallShearFluctuation::factor
(
    const label timeIndex,
    const scalar deltaT
)
{
    return max(scalar(0), 1 + fluctuation(timeIndex, deltaT));
}


void Foam::wallShearFluctuation::attach(const objectRegistry& runTime)
{
    runTimePtr_ = &runTime;
    statePtr_.reset
    (
        new uniformState
        (
            "nearBedForcing",
            typeName,
            runTime,
            [this](Ostream& os) { writeState(os); }
        )
    );
}


void Foam::wallShearFluctuation::restart
(
    const scalar time,
    const label timeIndex
)
{
    if (runTimePtr_)
    {
        IOobject io
        (
            uniformState::io
            (
                "nearBedForcing",
                typeName,
                runTimePtr_->time().timeName(),
                *runTimePtr_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        if (io.typeHeaderOk<IOdictionary>(true))
        {
            const IOdictionary dict(io);
            if (readState(dict))
            {
                Info<< typeName << ": restart at t = " << time
                    << " s (time index " << timeIndex << "): r continued"
                    << " from the state " << dict.objectPath()
                    << " (time index " << index_ << ", r " << r_ << ")"
                    << endl;
                return;
            }
        }
    }

    Info<< typeName << ": restart at t = " << time << " s (time index "
        << timeIndex << "): no state of this seed written at this time;"
        << " r is replayed from its seed to this time index, the values of"
        << " the uninterrupted run (with the same CFD step)" << endl;
}


void Foam::wallShearFluctuation::writeState(Ostream& os) const
{
    os.writeEntry("seed", seed_);
    os.writeEntry("timeIndex", index_);
    os.writeEntry("deltaT", deltaT_);
    os.writeEntry("r", r_);

    // The generator's state, its numbers one string each (a string token
    // holds at most 1024 characters; the state is 313 numbers of up to 20
    // digits)
    std::ostringstream oss;
    oss << engine_;
    std::istringstream iss(oss.str());
    DynamicList<string> numbers;
    std::string n;
    while (iss >> n)
    {
        numbers.append(string(n));
    }
    os.writeEntry("engine", stringList(numbers));
}


bool Foam::wallShearFluctuation::readState(const dictionary& dict)
{
    const label seed = dict.get<label>("seed");
    const label index = dict.get<label>("timeIndex");
    if (seed != seed_)
    {
        WarningInFunction
            << typeName << ": the state " << dict.name() << " is of seed "
            << seed << ", the model's is " << seed_ << ": not used"
            << endl;
        return false;
    }
    if (index < 0)
    {
        // nothing drawn when it was written: the sequence starts anew
        return false;
    }

    const stringList numbers(dict.get<stringList>("engine"));
    std::string text;
    for (const string& n : numbers)
    {
        text += n + ' ';
    }
    std::istringstream iss(text);
    std::mt19937_64 engine;
    iss >> engine;
    if (iss.fail())
    {
        FatalIOErrorInFunction(dict)
            << "entry 'engine' of " << dict.name() << ": "
            << numbers.size() << " numbers are not the state of a"
            << " std::mt19937_64" << exit(FatalIOError);
    }

    engine_ = engine;
    index_ = index;
    deltaT_ =
        dict.getCheck<scalar>("deltaT", scalarMinMax(VSMALL, GREAT));
    r_ = dict.get<scalar>("r");
    return true;
}


// ************************************************************************* //
