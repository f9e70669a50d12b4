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
    Foam::uniformState

Group
    grpDemCloud

Description
    A restart record written with the fields: the dictionary
    \<time\>/uniform/\<group\>/\<name\>, registered on the Time with
    AUTO_WRITE, so that Time::write() writes it beside the fields and the
    cloud at every write time (before the function objects execute: a run
    killed at any moment after a write finds it complete with the fields it
    belongs to), and read back at a restart from that time.

    The content is its owner's, given as a writer function: the erosion
    monitor's gathered series (group erosionMonitor, erosionMonitor::
    writeState/readState), a near-bed forcing model's random sequence
    (group nearBedForcing, wallShearFluctuation::writeState/readState).
    This class ties it to the Time's write, the place and the precision:
    17 significant digits in ASCII (IEEE 754 doubles round-trip exactly),
    whatever writePrecision is.

SourceFiles
    uniformState.C

\*---------------------------------------------------------------------------*/

#ifndef uniformState_H
#define uniformState_H

#include "regIOobject.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class uniformState Declaration
\*---------------------------------------------------------------------------*/

class uniformState
:
    public regIOobject
{
    // Private Data

        //- Writes the entries of the state
        std::function<void(Ostream&)> writer_;


    // Private Member Functions

        //- No copy construct
        uniformState(const uniformState&) = delete;

        //- No copy assignment
        void operator=(const uniformState&) = delete;


public:

    // Static Member Functions

        //- The IOobject of the record 'name' of 'group' at 'instance'
        //  (registered on runTime if registerObject)
        static IOobject io
        (
            const word& group,
            const word& name,
            const fileName& instance,
            const objectRegistry& runTime,
            const IOobject::readOption r,
            const IOobject::writeOption w,
            const bool registerObject
        );


    // Constructors

        //- Construct the record 'name' of 'group', registered on runTime,
        //  written at every write time by writer
        uniformState
        (
            const word& group,
            const word& name,
            const objectRegistry& runTime,
            const std::function<void(Ostream&)>& writer
        );


    //- Destructor
    virtual ~uniformState() = default;


    // Member Functions

        //- The class name in the file header: a plain dictionary
        //  (foamDictionary and IOdictionary read it)
        virtual const word& type() const;

        //- Write the owner's state (17 digits)
        virtual bool writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
