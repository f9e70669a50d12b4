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

Class
    Foam::nearBedForcingState

Group
    grpDemCoupling

Description
    The restart state of a near-bed forcing model, a dictionary
    \<time\>/uniform/nearBedForcing/\<model type\> written with the fields
    at every write time (registered on the Time, AUTO_WRITE: Time::write()
    writes it beside the fields and the cloud), and read at a restart from
    that time, so that the model continues its random sequence where the
    run was written without replaying it from the seed.

    The content is the model's (e.g. wallShearFluctuation::writeState,
    readState), given as a writer function; this class ties it to the
    Time's write, the place and the precision (17 significant digits:
    IEEE 754 doubles round-trip exactly).

SourceFiles
    nearBedForcingState.C

\*---------------------------------------------------------------------------*/

#ifndef nearBedForcingState_H
#define nearBedForcingState_H

#include "regIOobject.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class nearBedForcingState Declaration
\*---------------------------------------------------------------------------*/

class nearBedForcingState
:
    public regIOobject
{
    // Private Data

        //- Writes the entries of the state
        std::function<void(Ostream&)> writer_;


    // Private Member Functions

        //- No copy construct
        nearBedForcingState(const nearBedForcingState&) = delete;

        //- No copy assignment
        void operator=(const nearBedForcingState&) = delete;


public:

    // Static Member Functions

        //- The IOobject of the state of the model 'name' at 'instance'
        //  (registered on runTime if registerObject)
        static IOobject io
        (
            const word& name,
            const fileName& instance,
            const objectRegistry& runTime,
            const IOobject::readOption r,
            const IOobject::writeOption w,
            const bool registerObject
        );


    // Constructors

        //- Construct for the model 'name', registered on runTime, written
        //  at every write time by writer
        nearBedForcingState
        (
            const word& name,
            const objectRegistry& runTime,
            const std::function<void(Ostream&)>& writer
        );


    //- Destructor
    virtual ~nearBedForcingState() = default;


    // Member Functions

        //- The class name in the file header: a plain dictionary
        //  (foamDictionary and IOdictionary read it)
        virtual const word& type() const;

        //- Write the model's state (17 digits)
        virtual bool writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
