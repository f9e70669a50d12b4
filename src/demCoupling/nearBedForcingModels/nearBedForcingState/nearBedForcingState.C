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

#include "nearBedForcingState.H"
#include "IOdictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::IOobject Foam::nearBedForcingState::io
(
    const word& name,
    const fileName& instance,
    const objectRegistry& runTime,
    const IOobject::readOption r,
    const IOobject::writeOption w,
    const bool registerObject
)
{
    return IOobject
    (
        name,
        instance,
        "uniform"/word("nearBedForcing"),
        runTime,
        r,
        w,
        registerObject
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::nearBedForcingState::nearBedForcingState
(
    const word& name,
    const objectRegistry& runTime,
    const std::function<void(Ostream&)>& writer
)
:
    regIOobject
    (
        io
        (
            name,
            runTime.time().timeName(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE,
            true
        )
    ),
    writer_(writer)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::word& Foam::nearBedForcingState::type() const
{
    return IOdictionary::typeName;
}


bool Foam::nearBedForcingState::writeData(Ostream& os) const
{
    // Full precision whatever writePrecision is: this is state, not output
    const label oldPrecision = os.precision(17);
    writer_(os);
    os.precision(oldPrecision);
    return os.good();
}


// ************************************************************************* //
