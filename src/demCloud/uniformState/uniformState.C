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

#include "uniformState.H"
#include "IOdictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::IOobject Foam::uniformState::io
(
    const word& group,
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
        "uniform"/group,
        runTime,
        r,
        w,
        registerObject
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::uniformState::uniformState
(
    const word& group,
    const word& name,
    const objectRegistry& runTime,
    const std::function<void(Ostream&)>& writer
)
:
    regIOobject
    (
        io
        (
            group,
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

const Foam::word& Foam::uniformState::type() const
{
    return IOdictionary::typeName;
}


bool Foam::uniformState::writeData(Ostream& os) const
{
    // Full precision whatever writePrecision is: this is state, not output
    // (17 significant digits round-trip an IEEE 754 double). Written
    // straight to the stream: a dictionary entry built from a list would
    // pass through a string at the default precision
    const label oldPrecision = os.precision(17);
    writer_(os);
    os.precision(oldPrecision);
    return os.good();
}


// ************************************************************************* //
