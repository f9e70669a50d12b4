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

#include "grainStorage.H"
#include "Time.H"
#include "IOField.H"
#include "OFstream.H"
#include "IFstream.H"
#include "Pstream.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::grainStorage::writeList
(
    const Time& runTime,
    const word& instance,
    const fileName& local,
    const word& name,
    const UList<Type>& values
)
{
    const IOobject io
    (
        name,
        instance,
        local,
        runTime,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
    OFstream os(io.objectPath());
    os.precision(17);
    io.writeHeader(os, IOField<Type>::typeName);
    os  << values;
    IOobject::writeEndDivider(os);
}


template<class Type>
void Foam::grainStorage::readListFile
(
    const Time& runTime,
    const fileName& file,
    List<Type>& values
)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalIOErrorInFunction(is)
            << "Cannot read the grain file " << file
            << exit(FatalIOError);
    }
    IOobject io
    (
        file.name(),
        runTime.timeName(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << "No FoamFile header in the grain file " << file
            << exit(FatalIOError);
    }
    is >> values;
}


template<class Type>
void Foam::grainStorage::gatherAll(List<Type>& values)
{
    List<List<Type>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = values;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    values = ListListOps::combine<List<Type>>(all, accessOp<List<Type>>());
}


// ************************************************************************* //
